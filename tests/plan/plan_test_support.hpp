#pragma once
// Loading fixtures for the validator tests (tests/data/plan/ and inline PDDL) through the real parser.

#include <stdexcept>
#include <string>

#include "artiplan/pddl/parser.hpp"
#include "artiplan/plan/plan_file.hpp"
#include "artiplan/plan/validator.hpp"

namespace artiplan::plan::testing {

struct LoadedTask {
  pddl::Domain domain;
  pddl::Problem problem;
};

inline std::string data_file(const std::string& name) {
  return std::string(ARTIPLAN_TEST_DATA_DIR) + "/plan/" + name;
}
inline std::string bundled_domain_file(const std::string& name) {
  return std::string(ARTIPLAN_SOURCE_DIR) + "/domains/" + name;
}

inline LoadedTask load_task_files(const std::string& domain_path, const std::string& problem_path) {
  pddl::Diagnostics diagnostics;
  std::optional<pddl::Domain> domain = pddl::parse_domain_file(domain_path, diagnostics);
  if (!domain) throw std::runtime_error(diagnostics.format());
  std::optional<pddl::Problem> problem = pddl::parse_problem_file(problem_path, *domain, diagnostics);
  if (!problem) throw std::runtime_error(diagnostics.format());
  return {std::move(*domain), std::move(*problem)};
}

inline LoadedTask load_task(const std::string& domain_text, const std::string& problem_text) {
  pddl::Diagnostics diagnostics;
  std::optional<pddl::Domain> domain = pddl::parse_domain(domain_text, "<domain>", diagnostics);
  if (!domain) throw std::runtime_error(diagnostics.format());
  std::optional<pddl::Problem> problem = pddl::parse_problem(problem_text, "<problem>", *domain, diagnostics);
  if (!problem) throw std::runtime_error(diagnostics.format());
  return {std::move(*domain), std::move(*problem)};
}

/// The blocksworld fixture of tests/data/plan.
inline LoadedTask blocksworld() {
  return load_task_files(data_file("blocksworld-domain.pddl"), data_file("blocksworld-problem.pddl"));
}

inline Plan plan_of(const std::string& text) {
  pddl::Diagnostics diagnostics;
  std::optional<Plan> plan = parse_plan(text, "<plan>", diagnostics);
  if (!plan) throw std::runtime_error(diagnostics.format());
  return std::move(*plan);
}

inline Plan plan_file(const std::string& path) {
  pddl::Diagnostics diagnostics;
  std::optional<Plan> plan = parse_plan_file(path, diagnostics);
  if (!plan) throw std::runtime_error(diagnostics.format());
  return std::move(*plan);
}

inline ValidationResult validate_text(const LoadedTask& task, const std::string& plan_text,
                                      const ValidationOptions& options = {}) {
  return validate(task.domain, task.problem, plan_of(plan_text), options);
}

}  // namespace artiplan::plan::testing
