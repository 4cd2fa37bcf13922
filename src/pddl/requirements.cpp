#include "requirements.hpp"

#include <algorithm>
#include <array>
#include <string_view>

namespace artiplan::pddl::detail {
namespace {

constexpr std::array<std::string_view, 13> kSupported = {
    ":strips",          ":typing",          ":negative-preconditions",  ":equality",  ":disjunctive-preconditions",
    ":existential-preconditions",  ":universal-preconditions", ":quantified-preconditions", ":conditional-effects",
    ":adl",             ":derived-predicates", ":action-costs",          ":constants"};

// Declared numeric fluents are tolerated as long as only action costs are used (checked construct by construct).
constexpr std::array<std::string_view, 2> kToleratedNumeric = {":fluents", ":numeric-fluents"};

constexpr std::array<std::string_view, 8> kUnsupported = {
    ":durative-actions", ":duration-inequalities", ":continuous-effects", ":preferences",
    ":constraints",      ":timed-initial-literals", ":object-fluents",    ":time"};

template <std::size_t N>
bool contains(const std::array<std::string_view, N>& list, std::string_view name) {
  return std::find(list.begin(), list.end(), name) != list.end();
}

// Which declared requirements cover a feature (":adl" and ":quantified-preconditions" are bundles).
bool covers(std::string_view requirement, Features::Feature feature) {
  switch (feature) {
    case Features::typing:
      return requirement == ":typing" || requirement == ":adl";
    case Features::negative_preconditions:
      return requirement == ":negative-preconditions" || requirement == ":adl";
    case Features::equality:
      return requirement == ":equality" || requirement == ":adl";
    case Features::disjunctive_preconditions:
      return requirement == ":disjunctive-preconditions" || requirement == ":adl";
    case Features::existential_preconditions:
      return requirement == ":existential-preconditions" || requirement == ":quantified-preconditions" ||
             requirement == ":adl";
    case Features::universal_preconditions:
      return requirement == ":universal-preconditions" || requirement == ":quantified-preconditions" ||
             requirement == ":adl";
    case Features::conditional_effects:
      return requirement == ":conditional-effects" || requirement == ":adl";
    case Features::derived_predicates:
      return requirement == ":derived-predicates";
    case Features::action_costs:
      return requirement == ":action-costs" || requirement == ":fluents" || requirement == ":numeric-fluents";
    case Features::count:
      break;
  }
  return false;
}

const char* requirement_for(Features::Feature feature) {
  switch (feature) {
    case Features::typing:
      return ":typing";
    case Features::negative_preconditions:
      return ":negative-preconditions";
    case Features::equality:
      return ":equality";
    case Features::disjunctive_preconditions:
      return ":disjunctive-preconditions";
    case Features::existential_preconditions:
      return ":existential-preconditions";
    case Features::universal_preconditions:
      return ":universal-preconditions";
    case Features::conditional_effects:
      return ":conditional-effects";
    case Features::derived_predicates:
      return ":derived-predicates";
    case Features::action_costs:
      return ":action-costs";
    case Features::count:
      break;
  }
  return "";
}

}  // namespace

void check_requirement_names(const std::vector<Name>& declared, Diagnostics& diagnostics) {
  for (const Name& requirement : declared) {
    if (contains(kSupported, requirement.text)) continue;
    if (contains(kToleratedNumeric, requirement.text)) {
      diagnostics.warning(requirement.location, "requirement '" + requirement.text +
                                                    "' is accepted for action costs only (total-cost); other numeric "
                                                    "fluents are refused where they are used");
    } else if (contains(kUnsupported, requirement.text)) {
      diagnostics.error(requirement.location, "requirement '" + requirement.text + "' is not supported");
    } else {
      diagnostics.error(requirement.location, "unknown requirement '" + requirement.text + "'");
    }
  }
}

void warn_undeclared_requirements(const std::vector<Name>& declared, const Features& used, const Location&,
                                  Diagnostics& diagnostics) {
  for (int f = 0; f < Features::count; ++f) {
    const auto feature = static_cast<Features::Feature>(f);
    if (!used.first_use[f]) continue;
    const bool covered = std::any_of(declared.begin(), declared.end(),
                                     [&](const Name& requirement) { return covers(requirement.text, feature); });
    if (covered) continue;
    diagnostics.warning(*used.first_use[f], std::string("uses '") + used.construct[f] + "' but does not declare " +
                                                requirement_for(feature));
  }
}

}  // namespace artiplan::pddl::detail
