#include "plan/stratification.hpp"

#include <algorithm>
#include <map>

namespace artiplan::plan::detail {

namespace {

struct Dependency {
  std::size_t on;  // index of the derived predicate depended upon
  bool negative;
};

// Polarity flips under `not` and in the antecedent of `imply`; quantifiers keep it.
void collect(const pddl::Condition& c, bool negative, const std::map<std::string, std::size_t>& derived,
             std::vector<Dependency>& out) {
  using K = pddl::Condition::Kind;
  switch (c.kind) {
    case K::atom:
      if (const auto it = derived.find(c.atom.predicate); it != derived.end()) out.push_back({it->second, negative});
      break;
    case K::negation:
      for (const pddl::Condition& child : c.children) collect(child, !negative, derived, out);
      break;
    case K::implication:
      if (!c.children.empty()) collect(c.children[0], !negative, derived, out);
      for (std::size_t i = 1; i < c.children.size(); ++i) collect(c.children[i], negative, derived, out);
      break;
    default:
      for (const pddl::Condition& child : c.children) collect(child, negative, derived, out);
      break;
  }
}

}  // namespace

bool stratify(const pddl::Domain& domain, std::vector<std::uint32_t>& rule_strata, std::string& why) {
  std::map<std::string, std::size_t> derived;  // predicate name -> index
  for (const pddl::DerivedPredicate& d : domain.derived_predicates) derived.emplace(d.predicate, derived.size());
  std::vector<std::vector<Dependency>> dependencies(derived.size());
  for (const pddl::DerivedPredicate& d : domain.derived_predicates)
    collect(d.body, false, derived, dependencies[derived.at(d.predicate)]);

  // Raise strata until stable; a stratum beyond the number of predicates means a negative cycle.
  std::vector<std::uint32_t> stratum(derived.size(), 0);
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t p = 0; p < stratum.size(); ++p) {
      for (const Dependency& d : dependencies[p]) {
        const std::uint32_t need = stratum[d.on] + (d.negative ? 1 : 0);
        if (stratum[p] < need) {
          stratum[p] = need;
          changed = true;
          if (need > stratum.size()) {
            for (const auto& [name, index] : derived)
              if (index == p) why = "the derived predicate " + name + " depends negatively on itself (not stratifiable)";
            return false;
          }
        }
      }
    }
  }
  rule_strata.clear();
  for (const pddl::DerivedPredicate& d : domain.derived_predicates) rule_strata.push_back(stratum[derived.at(d.predicate)]);
  return true;
}

}  // namespace artiplan::plan::detail
