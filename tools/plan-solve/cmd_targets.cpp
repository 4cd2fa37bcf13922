// plan-solve targets: a plan of an articulated-object problem → joint targets for both arms of the robot.

#include <cctype>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "artiplan/articulated/decoding.hpp"
#include "artiplan/articulated/object_file.hpp"
#include "artiplan/pddl/parser.hpp"
#include "artiplan/plan/plan_file.hpp"
#include "artiplan/robot/targets.hpp"
#include "commands.hpp"

namespace artiplan::cli {

namespace {

struct TargetsOptions {
  std::string problem;
  std::string plan;
  std::string object;
  std::string scene;
  std::string robot;
  std::string domain;
  std::string output;
  bool all_infeasible = false;
};

/// Thrown for bad input: the message is printed as is, the exit code is exit_bad_input.
struct BadInput {
  std::string message;
};

/// The name after `(keyword` in PDDL text (e.g. "domain" in "(define (domain NAME)" or ":domain" in a
/// problem), lower-case; comments skipped. Enough to pick a bundled domain before parsing anything.
std::optional<std::string> declared_name(const std::string& text, const std::string& keyword) {
  std::string clean;
  clean.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == ';') {
      while (i < text.size() && text[i] != '\n') ++i;
      clean += ' ';
      continue;
    }
    clean += static_cast<char>(std::tolower(static_cast<unsigned char>(text[i])));
  }
  for (std::size_t at = clean.find('('); at != std::string::npos; at = clean.find('(', at + 1)) {
    std::size_t i = at + 1;
    while (i < clean.size() && std::isspace(static_cast<unsigned char>(clean[i]))) ++i;
    if (clean.compare(i, keyword.size(), keyword) != 0) continue;
    i += keyword.size();
    if (i >= clean.size() || !std::isspace(static_cast<unsigned char>(clean[i]))) continue;
    while (i < clean.size() && std::isspace(static_cast<unsigned char>(clean[i]))) ++i;
    std::size_t end = i;
    while (end < clean.size() && !std::isspace(static_cast<unsigned char>(clean[end])) && clean[end] != ')') ++end;
    if (end > i) return clean.substr(i, end - i);
  }
  return std::nullopt;
}

/// The bundled articulated domain whose name the problem declares.
std::string find_bundled_domain(const std::string& problem_path) {
  std::string problem_text;
  try {
    problem_text = read_file(problem_path);
  } catch (const std::runtime_error& e) {
    throw BadInput{e.what()};
  }
  const std::optional<std::string> wanted = declared_name(problem_text, ":domain");
  if (!wanted) throw BadInput{problem_path + ": no (:domain NAME) in the problem; pass --domain"};
  namespace fs = std::filesystem;
  const fs::path directory = fs::path(domains_directory()) / "articulated";
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(directory, error)) {
    if (entry.path().extension() != ".pddl") continue;
    try {
      if (declared_name(read_file(entry.path().string()), "domain") == wanted) return entry.path().string();
    } catch (const std::runtime_error&) {
      continue;  // an unreadable bundled file is not the one we want
    }
  }
  throw BadInput{problem_path + ": domain '" + *wanted + "' is not among the bundled domains in " + directory.string() +
                 "; pass --domain"};
}

struct Inputs {
  articulated::DecodedProblem problem;
  std::vector<articulated::DecodedStep> steps;
  articulated::ObjectDescription object;
  robot::Scene scene;
  std::vector<robot::Arm> arms;
  std::string robot_name;
};

Inputs read_inputs(const TargetsOptions& options) {
  Inputs inputs;
  const std::string domain_path = options.domain.empty() ? find_bundled_domain(options.problem) : options.domain;
  try {
    const pddl::Domain domain = pddl::load_domain(domain_path);
    const pddl::Problem problem = pddl::load_problem(options.problem, domain);
    inputs.problem = articulated::decode_problem(domain, problem);
  } catch (const pddl::PddlError& e) {
    throw BadInput{e.diagnostics().format()};
  } catch (const std::invalid_argument& e) {
    throw BadInput{options.problem + ": not an articulated-object problem: " + e.what()};
  }

  pddl::Diagnostics diagnostics;
  const std::optional<plan::Plan> plan = plan::parse_plan_file(options.plan, diagnostics);
  if (!plan) throw BadInput{diagnostics.format()};
  try {
    inputs.steps = articulated::decode_plan(inputs.problem, *plan);
  } catch (const std::invalid_argument& e) {
    throw BadInput{options.plan + ": " + e.what()};
  }

  try {
    inputs.object = articulated::load_object_description(options.object);
  } catch (const std::exception& e) {
    throw BadInput{e.what()};
  }
  if (inputs.object.object.num_links() != inputs.problem.joints)
    throw BadInput{options.object + ": the object has " + std::to_string(inputs.object.object.num_links()) +
                   " links, the problem " + std::to_string(inputs.problem.joints)};

  try {
    inputs.scene = options.scene.empty() ? robot::Scene{} : robot::load_scene(options.scene);
    const std::string urdf = options.robot.empty() ? bundled_directory("robots") + "/baxter.urdf" : options.robot;
    const robot::RobotModel model = robot::RobotModel::from_file(urdf);
    inputs.robot_name = model.name();
    inputs.arms = robot::make_arms(model, inputs.scene);
  } catch (const robot::SceneError& e) {
    throw BadInput{e.what()};
  } catch (const robot::RobotModelError& e) {
    throw BadInput{e.what()};
  }
  return inputs;
}

int run_targets(const TargetsOptions& options) {
  const std::string prefix = "plan-solve targets: error: ";
  Inputs inputs;
  try {
    inputs = read_inputs(options);
  } catch (const BadInput& bad) {
    std::cerr << prefix << bad.message << (bad.message.ends_with('\n') ? "" : "\n");
    return exit_bad_input;
  }

  robot::TargetOptions target_options;
  target_options.all_infeasible = options.all_infeasible;
  robot::TargetsResult result;
  try {
    result = robot::plan_targets(inputs.arms, inputs.scene, inputs.object.object, inputs.problem.initial_absolute,
                                 inputs.steps, target_options);
  } catch (const std::invalid_argument& e) {
    std::cerr << prefix << e.what() << "\n";
    return exit_bad_input;
  }
  if (!result.feasible()) {
    for (const robot::InfeasibleStep& step : result.infeasible) std::cerr << prefix << step.describe() << "\n";
    if (!options.all_infeasible)
      std::cerr << "plan-solve targets: stopped at the first infeasible step; --all-infeasible lists every one\n";
    return exit_unreachable;
  }

  const std::string text = robot::write_targets(result, inputs.robot_name);
  if (options.output.empty()) {
    std::cout << text;
    return exit_ok;
  }
  try {
    write_file(options.output, text);
  } catch (const std::runtime_error& e) {
    std::cerr << prefix << e.what() << "\n";
    return exit_bad_input;
  }
  std::size_t waypoints = 0;
  for (const robot::StepTargets& step : result.steps) waypoints += step.rotating.waypoints.size();
  std::cout << "targets: " << result.steps.size() << " steps, " << waypoints << " waypoints -> " << options.output
            << "\n";
  return exit_ok;
}

}  // namespace

Command targets_command() {
  return {
      "targets", "Turn a plan of an articulated-object problem into joint targets for both arms (exit 8: unreachable)",
      [](CLI::App& app) -> Runner {
        auto options = std::make_shared<TargetsOptions>();
        app.add_option("--problem", options->problem, "articulated-object problem (PDDL)")->required();
        app.add_option("--plan", options->plan, "plan in IPC format: one (action arg ...) a line")->required();
        app.add_option("--object", options->object, "object description (JSON): link lengths, base pose")->required();
        app.add_option("--scene", options->scene,
                       "scene (JSON): table frame, object pose, grasp settings, arms (default: Baxter at the "
                       "simulated table)");
        app.add_option("--robot", options->robot, "URDF of the robot (default: the bundled Baxter)");
        app.add_option("--domain", options->domain,
                       "domain (PDDL; default: the bundled domain the problem's :domain names)");
        app.add_flag("--all-infeasible", options->all_infeasible, "go on past an infeasible step and list every one");
        app.add_option("-o,--output", options->output, "targets.json to write (default: standard output)");
        return [options]() -> int { return run_targets(*options); };
      }};
}

}  // namespace artiplan::cli
