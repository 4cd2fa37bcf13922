// Search benchmark: the paper's grid on the conditional articulated model (and larger objects), the basic
// model up to 1000 joints, and IPC domains; prints markdown tables (see docs/benchmarks.md, "## Search").
//
//   bench_search articulated [--domains DIR] [--engine E] [--option NAME=VALUE]... [--time-limit S] [--seeds N]
//                            [--sizes 5,10,15,20] [--granularities 90,60,30] [--model conditional|basic]
//   bench_search ipc DOMAIN_DIR... [--engine E] [--option NAME=VALUE]... [--time-limit S] [--problems 5]
//
// Engines and their options are the registry's (plan-solve engines); a bad one stops the run before it starts.
//
// Every plan is checked with the lifted validator (plan module) before it is counted.

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "artiplan/articulated/decoding.hpp"
#include "artiplan/articulated/encoding.hpp"
#include "artiplan/articulated/generator.hpp"
#include "artiplan/pddl/parser.hpp"
#include "artiplan/plan/validator.hpp"
#include "artiplan/planner.hpp"
#include "artiplan/search/search.hpp"

namespace {

using namespace artiplan;

struct Run {
  search::Status status = search::Status::unsupported;
  double ground_seconds = 0, search_seconds = 0, total_seconds = 0;
  std::uint64_t expanded = 0;
  std::size_t length = 0;
  bool valid = false;
  std::string engine;
};

// The engine and its options (NAME=VALUE texts), checked against the registry.
search::SearchOptions search_options(const std::string& engine, const std::vector<std::string>& assignments) {
  search::SearchOptions options;
  options.engine = engine;
  for (const std::string& assignment : assignments) {
    const std::size_t equals = assignment.find('=');
    if (equals == std::string::npos) throw std::runtime_error("--option takes NAME=VALUE (got '" + assignment + "')");
    const std::string problem = search::set_option_from_text(engine, assignment.substr(0, equals),
                                                             assignment.substr(equals + 1), options.engine_options);
    if (!problem.empty()) throw std::runtime_error(problem);
  }
  if (const std::string problem = search::check_engine_options(engine, options.engine_options); !problem.empty())
    throw std::runtime_error(problem);
  return options;
}

// Grounding and search under the planner's budget (its clock starts when it is made).
Run solve(Planner planner, const search::SearchOptions& options) {
  Run run;
  const Outcome outcome = planner.solve(options);
  run.status = outcome.status.value_or(search::Status::unsupported);
  if (outcome.code == Code::time_limit) run.status = search::Status::time_limit;
  run.ground_seconds = outcome.timings.ground_seconds;
  run.search_seconds = outcome.timings.search_seconds;
  run.total_seconds = outcome.timings.total_seconds;
  run.expanded = outcome.statistics.expanded;
  run.length = outcome.plan.size();
  run.engine = outcome.engine;
  run.valid = outcome.solved() && planner.validate(outcome.plan).valid;
  return run;
}

std::vector<int> parse_list(const std::string& text) {
  std::vector<int> values;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) values.push_back(std::stoi(item));
  return values;
}

int run_articulated(const std::vector<std::string>& args) {
  std::string domains = "domains", engine = "auto", model_name = "conditional";
  std::vector<std::string> assignments;
  double limit = 30;
  int seeds = 3;
  std::vector<int> sizes{5, 10, 15, 20}, granularities{90, 60, 30};
  for (std::size_t i = 0; i + 1 < args.size(); i += 2) {
    if (args[i] == "--domains")
      domains = args[i + 1];
    else if (args[i] == "--engine")
      engine = args[i + 1];
    else if (args[i] == "--option")
      assignments.push_back(args[i + 1]);
    else if (args[i] == "--time-limit")
      limit = std::stod(args[i + 1]);
    else if (args[i] == "--seeds")
      seeds = std::stoi(args[i + 1]);
    else if (args[i] == "--sizes")
      sizes = parse_list(args[i + 1]);
    else if (args[i] == "--granularities")
      granularities = parse_list(args[i + 1]);
    else if (args[i] == "--model")
      model_name = args[i + 1];
    else
      throw std::runtime_error("unknown option " + args[i]);
  }
  const search::SearchOptions options = search_options(engine, assignments);
  const articulated::Model model = model_name == "basic" ? articulated::Model::basic : articulated::Model::conditional;
  const pddl::Domain domain = pddl::load_domain(domains + "/" + articulated::domain_path(model));
  const Budget budget{.time_seconds = limit, .memory_mib = 3072};
  std::cout << "| model | joints | granularity | seed | engine | status | time (s) | search (s) | expanded | length | "
               "optimal | valid |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (int granularity : granularities)
    for (int joints : sizes) {
      double time_sum = 0, length_sum = 0, optimal_sum = 0;
      int solved = 0;
      for (int seed = 1; seed <= seeds; ++seed) {
        articulated::GeneratorOptions g;
        g.model = model;
        g.joints = static_cast<std::size_t>(joints);
        g.granularity_deg = granularity;
        g.seed = static_cast<std::uint64_t>(seed);
        g.initial = articulated::InitialShape::random;
        const articulated::ProblemSpec spec = articulated::generate_spec(g);
        std::vector<double> from, to;
        for (int v : spec.initial_steps) from.push_back(v * granularity);
        for (int v : spec.goal_steps) to.push_back(v * granularity);
        const std::size_t optimal = articulated::optimal_plan_length(from, to, granularity);
        pddl::Problem problem = pddl::load_problem_string(articulated::encode_problem(model, spec), domain);
        const Run run = solve(Planner::from_ast(domain, std::move(problem), budget), options);
        std::printf("| %s | %d | %d | %d | %s | %s | %.3f | %.3f | %llu | %zu | %zu | %s |\n", model_name.c_str(),
                    joints, granularity, seed, run.engine.c_str(), search::to_string(run.status), run.total_seconds,
                    run.search_seconds, static_cast<unsigned long long>(run.expanded), run.length, optimal,
                    run.valid ? "yes" : "no");
        std::fflush(stdout);
        if (run.status == search::Status::solved && run.valid) {
          ++solved;
          time_sum += run.total_seconds;
          length_sum += static_cast<double>(run.length);
          optimal_sum += static_cast<double>(optimal);
        }
      }
      std::fprintf(stderr, "%s %d joints %d deg: solved %d/%d, mean time %.3f s, length/optimal %.3f\n",
                   model_name.c_str(), joints, granularity, solved, seeds, solved ? time_sum / solved : 0.0,
                   optimal_sum > 0 ? length_sum / optimal_sum : 1.0);
    }
  return 0;
}

int ipc(const std::vector<std::string>& args) {
  std::string engine = "auto";
  std::vector<std::string> assignments;
  double limit = 60;
  std::size_t problems = 5;
  std::vector<std::string> dirs;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--engine" && i + 1 < args.size())
      engine = args[++i];
    else if (args[i] == "--option" && i + 1 < args.size())
      assignments.push_back(args[++i]);
    else if (args[i] == "--time-limit" && i + 1 < args.size())
      limit = std::stod(args[++i]);
    else if (args[i] == "--problems" && i + 1 < args.size())
      problems = std::stoul(args[++i]);
    else
      dirs.push_back(args[i]);
  }
  namespace fs = std::filesystem;
  const search::SearchOptions options = search_options(engine, assignments);
  const Budget budget{.time_seconds = limit, .memory_mib = 3072};
  std::cout << "| domain | problem | engine | status | time (s) | expanded | length | valid |\n"
               "|---|---|---|---|---|---|---|---|\n";
  for (const std::string& dir : dirs) {
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir)) {
      const std::string name = entry.path().filename().string();
      if (entry.path().extension() == ".pddl" && name.find("domain") == std::string::npos)
        files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    if (files.size() > problems) files.resize(problems);
    int solved = 0;
    double time_sum = 0;
    for (const fs::path& problem_path : files) {
      // domain.pddl, or a per-problem domain (pNN-domain.pddl / domain_pNN.pddl).
      const std::string stem = problem_path.stem().string();
      fs::path domain_path = fs::path(dir) / "domain.pddl";
      const std::string prefix = stem.substr(0, stem.find('-'));  // psr-small: p01-s2-n1-l2-f50 -> p01-domain
      for (const fs::path& candidate :
           {fs::path(dir) / (prefix + "-domain.pddl"), fs::path(dir) / (stem + "-domain.pddl"),
            fs::path(dir) / ("domain_" + stem + ".pddl")})
        if (fs::exists(candidate)) domain_path = candidate;
      Run run;
      std::string error;
      try {
        Planner planner = Planner::from_files(domain_path.string(), problem_path.string(), budget);
        if (!planner.loaded().ok()) throw std::runtime_error(planner.loaded().message);
        run = solve(std::move(planner), options);
      } catch (const std::exception& e) {
        error = e.what();
        error = error.substr(0, std::min<std::size_t>(error.find('\n'), 60));
      }
      const std::string status = error.empty() ? search::to_string(run.status) : "error: " + error;
      std::printf("| %s | %s | %s | %s | %.2f | %llu | %zu | %s |\n", fs::path(dir).filename().c_str(),
                  problem_path.filename().c_str(), run.engine.c_str(), status.c_str(), run.total_seconds,
                  static_cast<unsigned long long>(run.expanded), run.length, run.valid ? "yes" : "no");
      std::fflush(stdout);
      if (error.empty() && run.status == search::Status::solved && run.valid) {
        ++solved;
        time_sum += run.total_seconds;
      }
    }
    std::fprintf(stderr, "%s: %d/%zu solved, total time of solved %.2f s\n", fs::path(dir).filename().c_str(), solved,
                 files.size(), time_sum);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) try {
  if (argc < 2) {
    std::cerr << "usage: bench_search articulated [options] | bench_search ipc DOMAIN_DIR... [options]\n";
    return 2;
  }
  const std::string mode = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  if (mode == "articulated") return run_articulated(args);
  if (mode == "ipc") return ipc(args);
  std::cerr << "unknown mode " << mode << "\n";
  return 2;
} catch (const std::exception& e) {
  std::cerr << "bench_search: " << e.what() << "\n";
  return 1;
}
