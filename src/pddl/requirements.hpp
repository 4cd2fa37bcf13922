#pragma once
// The :requirements a file declares versus the constructs it uses. Undeclared but supported constructs are
// accepted with a warning (as Fast Downward does); unsupported requirements are refused.

#include <optional>
#include <string>
#include <vector>

#include "artiplan/pddl/ast.hpp"
#include "artiplan/pddl/diagnostics.hpp"

namespace artiplan::pddl::detail {

/// The first place each requirement-bearing construct was used.
struct Features {
  enum Feature {
    typing,
    negative_preconditions,
    equality,
    disjunctive_preconditions,
    existential_preconditions,
    universal_preconditions,
    conditional_effects,
    derived_predicates,
    action_costs,
    count
  };
  std::optional<Location> first_use[count];
  const char* construct[count] = {};  ///< what was used, for the message ("when", "exists", ...)

  void use(Feature feature, const Location& where, const char* what) {
    if (!first_use[feature]) {
      first_use[feature] = where;
      construct[feature] = what;
    }
  }
};

/// Reports unknown and unsupported requirements (errors) in `declared`.
void check_requirement_names(const std::vector<Name>& declared, Diagnostics& diagnostics);

/// Warns for every feature in `used` that no requirement in `declared` covers.
void warn_undeclared_requirements(const std::vector<Name>& declared, const Features& used, const Location& where,
                                  Diagnostics& diagnostics);

}  // namespace artiplan::pddl::detail
