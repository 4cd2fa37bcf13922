// plan-solve validate: checks a plan against the lifted domain and problem (the independent witness).

#include <algorithm>
#include <iostream>
#include <iterator>
#include <memory>
#include <nlohmann/json.hpp>

#include "artiplan/pddl/parser.hpp"
#include "artiplan/plan/plan_file.hpp"
#include "artiplan/plan/validator.hpp"
#include "commands.hpp"

namespace artiplan::cli {

namespace {

struct ValidateOptions {
  std::string domain;
  std::string problem;
  std::string plan;
  bool json = false;
  bool verbose = false;
};

// What a step changed, from the states before and after it (derived atoms included, marked as such).
struct StepDelta {
  std::vector<std::string> added;
  std::vector<std::string> deleted;
};

std::vector<std::string> all_atoms(const plan::StateSnapshot& state) {
  std::vector<std::string> atoms = state.atoms;
  for (const std::string& d : state.derived) atoms.push_back(d + " [derived]");
  std::sort(atoms.begin(), atoms.end());
  return atoms;
}

StepDelta delta(const plan::StateSnapshot& before, const plan::StateSnapshot& after) {
  const std::vector<std::string> a = all_atoms(before);
  const std::vector<std::string> b = all_atoms(after);
  StepDelta d;
  std::set_difference(b.begin(), b.end(), a.begin(), a.end(), std::back_inserter(d.added));
  std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(d.deleted));
  return d;
}

int report_bad_input(const ValidateOptions& options, const std::string& message) {
  if (options.json) {
    std::cout << nlohmann::json{{"valid", false}, {"error", message}}.dump(2) << "\n";
  }
  std::cerr << message;
  if (!message.empty() && message.back() != '\n') std::cerr << "\n";
  return exit_bad_input;
}

void print_text(const ValidateOptions& options, const plan::Plan& steps, const plan::ValidationResult& result) {
  if (options.verbose) {
    for (std::size_t i = 0; i + 1 < result.states.size(); ++i) {
      std::cout << "step " << i + 1 << " " << steps[i].str() << "\n";
      const StepDelta d = delta(result.states[i], result.states[i + 1]);
      for (const std::string& atom : d.deleted) std::cout << "  - " << atom << "\n";
      for (const std::string& atom : d.added) std::cout << "  + " << atom << "\n";
    }
  }
  std::cout << result.summary() << "\n";
  if (!result.valid && result.failed_location.known()) std::cout << "  at " << result.failed_location.str() << "\n";
}

void print_json(const ValidateOptions& options, const plan::Plan& steps, const plan::ValidationResult& result) {
  nlohmann::json out{{"valid", result.valid}, {"length", result.length},     {"steps_applied", result.steps_applied},
                     {"cost", result.cost},   {"metric", result.has_metric}, {"summary", result.summary()}};
  if (result.valid) {
    out["failure"] = nullptr;
  } else {
    nlohmann::json failure{{"kind", plan::to_string(result.failure)}, {"reason", result.reason}};
    if (result.failed_step > 0) {
      failure["step"] = result.failed_step;
      failure["action"] = result.failed_action;
      if (result.failed_location.known()) failure["location"] = result.failed_location.str();
    }
    if (!result.failed_condition.empty()) failure["condition"] = result.failed_condition;
    out["failure"] = failure;
  }
  if (options.verbose) {
    nlohmann::json trace = nlohmann::json::array();
    for (std::size_t i = 0; i + 1 < result.states.size(); ++i) {
      const StepDelta d = delta(result.states[i], result.states[i + 1]);
      trace.push_back({{"step", i + 1}, {"action", steps[i].str()}, {"added", d.added}, {"deleted", d.deleted}});
    }
    out["trace"] = trace;
  }
  std::cout << out.dump(2) << "\n";
}

int run_validate(const ValidateOptions& options) {
  pddl::Diagnostics diagnostics;
  const std::optional<pddl::Domain> domain = pddl::parse_domain_file(options.domain, diagnostics);
  if (!domain) return report_bad_input(options, diagnostics.format());
  const std::optional<pddl::Problem> problem = pddl::parse_problem_file(options.problem, *domain, diagnostics);
  if (!problem) return report_bad_input(options, diagnostics.format());
  const std::optional<plan::Plan> steps = plan::parse_plan_file(options.plan, diagnostics);
  if (!steps) return report_bad_input(options, diagnostics.format());
  if (!diagnostics.all().empty() && options.verbose) std::cerr << diagnostics.format();  // warnings

  plan::ValidationOptions validation;
  validation.keep_trace = options.verbose;
  const plan::ValidationResult result = plan::validate(*domain, *problem, *steps, validation);
  if (result.failure == plan::Failure::invalid_task || result.failure == plan::Failure::unsupported) {
    const int code = report_bad_input(options, "plan-solve validate: error: " + result.summary());
    return result.failure == plan::Failure::unsupported ? exit_unsupported : code;
  }
  if (options.json) {
    print_json(options, *steps, result);
  } else {
    print_text(options, *steps, result);
  }
  return result.valid ? exit_ok : exit_invalid_plan;
}

}  // namespace

Command validate_command() {
  return {"validate", "Check a plan against the lifted domain and problem (exit 0 valid, 1 invalid, 2 bad input)",
          [](CLI::App& app) -> Runner {
            auto options = std::make_shared<ValidateOptions>();
            app.add_option("domain", options->domain, "PDDL domain file")->required();
            app.add_option("problem", options->problem, "PDDL problem file")->required();
            app.add_option("plan", options->plan, "plan in IPC format: one (action arg ...) a line")->required();
            app.add_flag("--json", options->json, "print the result as one JSON document");
            app.add_flag("--verbose", options->verbose, "print what every step adds and deletes");
            return [options]() -> int { return run_validate(*options); };
          }};
}

}  // namespace artiplan::cli
