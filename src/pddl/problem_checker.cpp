// Semantic checks of a problem against its domain: domain name, objects, initial facts, goal, metric.
#include <unordered_map>

#include "checker.hpp"
#include "formula_checker.hpp"
#include "requirements.hpp"
#include "symbols.hpp"

namespace artiplan::pddl::detail {
namespace {

void check_domain_name(const Problem& problem, const Domain& domain, Diagnostics& diagnostics) {
  if (problem.domain_name.empty()) {
    diagnostics.warning(problem.location,
                        "the problem has no (:domain ...) section; assuming domain '" + domain.name + "'");
  } else if (problem.domain_name != domain.name) {
    diagnostics.error(problem.domain_name_location, "the problem is for domain '" + problem.domain_name +
                                                        "', but the domain given is '" + domain.name + "'");
  }
}

// Objects: known types; an object that repeats a domain constant or an earlier object with the same type is
// dropped with a warning (IPC files do this), one with another type is an error.
void check_objects(Problem& problem, const Symbols& symbols, bool typed_domain, Diagnostics& diagnostics,
                   Features& features) {
  NameMap<std::size_t> seen;  // name -> index of its first declaration
  std::vector<const TypedName*> untyped;
  seen.reserve(problem.objects.size());
  // Names only: the map is rebuilt with pointers once the kept objects are final.
  std::vector<bool> keep(problem.objects.size(), true);
  bool dropped = false;
  for (std::size_t i = 0; i < problem.objects.size(); ++i) {
    const TypedName& object = problem.objects[i];
    if (!object.types.empty()) features.use(Features::typing, object.location, "- type");
    bool known_types = true;
    for (const std::string& type : object.types) {
      if (!symbols.has_type(type)) {
        diagnostics.error(object.location, "unknown type '" + type + "' for object '" + object.name + "'");
        known_types = false;
      }
    }
    if (const TypedName* constant = symbols.constant(object.name)) {
      if (known_types && symbols.fits(object.types, constant->types) && symbols.fits(constant->types, object.types)) {
        diagnostics.warning(object.location, "object '" + object.name + "' is also a domain constant (declared at " +
                                                 constant->location.str() + "); using the constant");
      } else {
        diagnostics.error(object.location, "object '" + object.name + "' of type '" + type_string(object.types) +
                                               "' clashes with the domain constant of type '" +
                                               type_string(constant->types) + "'");
      }
      keep[i] = false;
      dropped = true;
      continue;
    }
    const auto [first, inserted] = seen.emplace(object.name, i);
    if (!inserted) {
      const TypedName& earlier = problem.objects[first->second];
      if (symbols.fits(object.types, earlier.types) && symbols.fits(earlier.types, object.types)) {
        diagnostics.warning(object.location, "object '" + object.name + "' is declared twice (first at " +
                                                 earlier.location.str() + "), with the same type; ignoring this one");
      } else {
        diagnostics.error(object.location, "duplicate object '" + object.name + "' of type '" +
                                               type_string(object.types) + "' (first declared at " +
                                               earlier.location.str() + " of type '" + type_string(earlier.types) +
                                               "')");
      }
      keep[i] = false;
      dropped = true;
      continue;
    }
    if (object.types.empty() && typed_domain) untyped.push_back(&object);
  }
  if (!untyped.empty()) {
    std::string names;
    for (std::size_t k = 0; k < untyped.size() && k < 5; ++k) names += (k ? ", '" : "'") + untyped[k]->name + "'";
    if (untyped.size() > 5) names += ", ...";
    diagnostics.warning(untyped.front()->location,
                        std::to_string(untyped.size()) + (untyped.size() == 1 ? " object has" : " objects have") +
                            " no type in a typed domain (" + names + "); of type object, " +
                            (untyped.size() == 1 ? "it fits" : "they fit") + " only parameters of type object");
  }
  if (!dropped) return;
  std::vector<TypedName> kept;
  for (std::size_t i = 0; i < problem.objects.size(); ++i) {
    if (keep[i]) kept.push_back(std::move(problem.objects[i]));
  }
  problem.objects = std::move(kept);
}

}  // namespace

void check_problem(Problem& problem, const Domain& domain, Diagnostics& diagnostics) {
  check_domain_name(problem, domain, diagnostics);
  check_requirement_names(problem.requirements, diagnostics);
  const Symbols symbols(domain);
  Features features;
  check_objects(problem, symbols, !domain.types.empty(), diagnostics, features);

  NameMap<const TypedName*> objects;
  objects.reserve(problem.objects.size());
  for (const TypedName& object : problem.objects) objects.emplace(object.name, &object);
  FormulaChecker checker(symbols, diagnostics, features, &objects);

  for (const Atom& fact : problem.init) {
    if (symbols.is_derived(fact.predicate)) {
      diagnostics.error(fact.location, "derived predicate '" + fact.predicate + "' cannot be in :init");
      continue;
    }
    checker.ground_atom(fact);
  }
  for (const NumericFact& fact : problem.numeric_init) {
    features.use(Features::action_costs, fact.location, "=");
    const FunctionDeclaration* function = symbols.function(fact.function.predicate);
    if (function == nullptr) {
      diagnostics.error(fact.function.location, "unknown function '" + fact.function.predicate + "'");
      continue;
    }
    Effect as_effect;  // (= (f o...) v) is checked like (increase (f o...) v)
    as_effect.kind = Effect::Kind::increase;
    as_effect.atom = fact.function;
    as_effect.location = fact.location;
    Scope scope;
    checker.effect(as_effect, scope);
    if (fact.value < 0) diagnostics.error(fact.location, "action costs must not be negative");
  }
  Scope scope;
  checker.condition(problem.goal, scope);
  if (problem.metric) {
    features.use(Features::action_costs, problem.metric->location, ":metric");
    if (symbols.function("total-cost") == nullptr) {
      diagnostics.warning(problem.metric->location, "the metric uses (total-cost), which the domain does not declare");
    }
  }

  // Requirements may be declared in either file.
  std::vector<Name> declared = domain.requirements;
  declared.insert(declared.end(), problem.requirements.begin(), problem.requirements.end());
  if (!domain.types.empty()) features.first_use[Features::typing].reset();  // already judged with the domain
  warn_undeclared_requirements(declared, features, problem.location, diagnostics);
}

}  // namespace artiplan::pddl::detail
