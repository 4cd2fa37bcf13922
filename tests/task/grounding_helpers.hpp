#pragma once
// Helpers for the grounder tests: ground PDDL text, look facts and operators up by name.

#include <optional>
#include <string>
#include <string_view>

#include "artiplan/pddl/parser.hpp"
#include "artiplan/task/grounder.hpp"

namespace artiplan::testing {

inline task::Task ground_text(std::string_view domain_text, std::string_view problem_text,
                              const task::GroundingOptions& options = {},
                              task::GroundingStatistics* statistics = nullptr) {
  const pddl::Domain domain = pddl::load_domain_string(domain_text);
  const pddl::Problem problem = pddl::load_problem_string(problem_text, domain);
  return task::ground(domain, problem, options, statistics);
}

inline task::Task ground_files(const std::string& domain_path, const std::string& problem_path,
                               const task::GroundingOptions& options = {},
                               task::GroundingStatistics* statistics = nullptr) {
  const pddl::Domain domain = pddl::load_domain(domain_path);
  const pddl::Problem problem = pddl::load_problem(problem_path, domain);
  return task::ground(domain, problem, options, statistics);
}

inline std::optional<task::FactId> find_fact(const task::Task& t, std::string_view name) {
  for (std::size_t f = 0; f < t.num_facts(); ++f)
    if (t.fact(static_cast<task::FactId>(f)).name == name) return static_cast<task::FactId>(f);
  return std::nullopt;
}

inline std::size_t count_facts_with_prefix(const task::Task& t, std::string_view prefix) {
  std::size_t n = 0;
  for (std::size_t f = 0; f < t.num_facts(); ++f)
    if (t.fact(static_cast<task::FactId>(f)).name.starts_with(prefix)) ++n;
  return n;
}

inline std::size_t count_operators(const task::Task& t, std::string_view name) {
  std::size_t n = 0;
  for (std::size_t o = 0; o < t.num_operators(); ++o)
    if (t.op(static_cast<task::OperatorId>(o)).name == name) ++n;
  return n;
}

inline std::optional<task::OperatorId> find_operator(const task::Task& t, std::string_view label) {
  for (std::size_t o = 0; o < t.num_operators(); ++o)
    if (t.operator_label(static_cast<task::OperatorId>(o)) == label) return static_cast<task::OperatorId>(o);
  return std::nullopt;
}

inline std::string bundled(const std::string& relative) { return std::string(ARTIPLAN_SOURCE_DIR) + "/domains/" + relative; }

}  // namespace artiplan::testing
