// plan-solve generate: writes a random articulated-object problem for the bundled domain of a model.

#include <iostream>
#include <map>
#include <memory>

#include "artiplan/articulated/generator.hpp"
#include "commands.hpp"

namespace artiplan::cli {

namespace {
struct GenerateOptions {
  std::string model = "basic";
  std::size_t joints = 0;
  int granularity = 0;
  std::uint64_t seed = 0;
  std::string initial = "straight";
  std::string distribution = "normal";
  double sigma = 90;
  std::string output;
};
}  // namespace

Command generate_command() {
  return {
      "generate", "Write a random articulated-object problem (basic, conditional, authors or two-sided model)",
      [](CLI::App& app) -> Runner {
        auto options = std::make_shared<GenerateOptions>();
        app.add_option("--model", options->model,
                       "PDDL model: basic (relative angles), conditional (absolute), authors (the seed authors' "
                       "conditional encoding) or two-sided (either side of a joint turns)")
            ->required()
            ->check(CLI::IsMember({"basic", "conditional", "authors", "two-sided"}));
        app.add_option("--joints", options->joints, "number of joints (= links)")->required();
        app.add_option("--granularity", options->granularity, "rotation step in degrees, a divisor of 360")->required();
        app.add_option("--seed", options->seed, "seed of the random generator")->required();
        app.add_option("--init", options->initial, "initial configuration: straight (all 0) or random")
            ->check(CLI::IsMember({"straight", "random"}))
            ->capture_default_str();
        app.add_option("--distribution", options->distribution, "link orientations: normal or uniform")
            ->check(CLI::IsMember({"normal", "uniform"}))
            ->capture_default_str();
        app.add_option("--sigma", options->sigma, "standard deviation of the normal distribution, degrees")
            ->capture_default_str();
        app.add_option("-o,--output", options->output, "output file (default: standard output)");
        return [options]() -> int {
          articulated::GeneratorOptions generator;
          generator.model = options->model == "basic" ? articulated::Model::basic : articulated::Model::conditional;
          generator.variant = articulated::variant_named(options->model);
          generator.joints = options->joints;
          generator.granularity_deg = options->granularity;
          generator.seed = options->seed;
          generator.initial =
              options->initial == "straight" ? articulated::InitialShape::straight : articulated::InitialShape::random;
          generator.distribution = options->distribution == "normal" ? articulated::Distribution::normal
                                                                     : articulated::Distribution::uniform;
          generator.sigma_deg = options->sigma;
          std::string text;
          try {
            text = articulated::generate_problem(generator);
          } catch (const std::invalid_argument& e) {
            std::cerr << "plan-solve generate: error: " << e.what() << "\n";
            return exit_bad_input;
          }
          if (options->output.empty()) {
            std::cout << text;
            return exit_ok;
          }
          try {
            write_file(options->output, text);
          } catch (const std::runtime_error& e) {
            std::cerr << "plan-solve generate: error: " << e.what() << "\n";
            return exit_bad_input;
          }
          return exit_ok;
        };
      }};
}

}  // namespace artiplan::cli
