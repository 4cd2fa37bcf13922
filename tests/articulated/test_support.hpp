#pragma once
// Shared helpers of the articulated tests: the bundled domains and generated problems, parsed.

#include <string>

#include "artiplan/articulated/encoding.hpp"
#include "artiplan/articulated/generator.hpp"
#include "artiplan/pddl/ast.hpp"
#include "artiplan/pddl/parser.hpp"

namespace artiplan::articulated::testing {

inline std::string domain_file(Model model) {
  return std::string(ARTIPLAN_SOURCE_DIR) + "/domains/" + domain_path(model);
}

/// The bundled domain of `model`, parsed once per process.
inline const pddl::Domain& domain(Model model) {
  static const pddl::Domain basic = pddl::load_domain(domain_file(Model::basic));
  static const pddl::Domain conditional = pddl::load_domain(domain_file(Model::conditional));
  return model == Model::basic ? basic : conditional;
}

inline pddl::Problem parse(Model model, const std::string& text) {
  return pddl::load_problem_string(text, domain(model), "<generated>");
}

/// Absolute orientations in degrees from steps of δ.
inline std::vector<double> degrees(const std::vector<int>& steps, int delta) {
  std::vector<double> result;
  for (int s : steps) result.push_back(static_cast<double>(s) * delta);
  return result;
}

}  // namespace artiplan::articulated::testing
