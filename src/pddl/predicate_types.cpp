#include "predicate_types.hpp"

#include <unordered_set>
#include <utility>

namespace artiplan::pddl::detail {
namespace {

class PredicateTypeRewriter {
 public:
  PredicateTypeRewriter(const Domain& domain, Diagnostics& diagnostics) : diagnostics_(diagnostics) {
    types_.insert("object");
    for (const TypeDeclaration& type : domain.types) {
      types_.insert(type.name);
      for (const std::string& parent : type.parents) types_.insert(parent);
    }
    for (const PredicateDeclaration& predicate : domain.predicates) {
      if (predicate.parameters.size() == 1) unary_.insert(predicate.name);
    }
  }

  void condition(Condition& c) {
    for (Condition& child : c.children) condition(child);
    if (c.kind != Condition::Kind::exists && c.kind != Condition::Kind::forall) return;
    std::vector<Condition> guards = take_guards(c.variables);
    if (guards.empty() || c.children.empty()) return;
    Condition guard = conjunction(std::move(guards), c.location);
    Condition body = std::move(c.children.front());
    Condition rewritten;
    rewritten.location = c.location;
    rewritten.kind = c.kind == Condition::Kind::exists ? Condition::Kind::conjunction : Condition::Kind::implication;
    rewritten.children.push_back(std::move(guard));
    rewritten.children.push_back(std::move(body));
    c.children.front() = std::move(rewritten);
  }

  void effect(Effect& e) {
    if (e.condition) condition(*e.condition);
    for (Effect& child : e.children) effect(child);
    if (e.kind != Effect::Kind::forall || e.children.empty()) return;
    std::vector<Condition> guards = take_guards(e.variables);
    if (guards.empty()) return;
    Effect when;
    when.kind = Effect::Kind::when;
    when.location = e.location;
    when.condition = conjunction(std::move(guards), e.location);
    when.children.push_back(std::move(e.children.front()));
    e.children.front() = std::move(when);
  }

 private:
  // The guard atoms for the variables typed by a unary predicate; those variables become untyped.
  std::vector<Condition> take_guards(std::vector<TypedName>& variables) {
    std::vector<Condition> guards;
    for (TypedName& variable : variables) {
      if (variable.types.size() != 1) continue;
      const std::string& type = variable.types.front();
      if (types_.count(type) != 0 || unary_.count(type) == 0) continue;
      diagnostics_.warning(variable.location, "'" + type + "' is a unary predicate, not a type: '" + variable.name +
                                                  " - " + type + "' is read as an untyped " + variable.name +
                                                  " for which (" + type + " " + variable.name + ") holds");
      Condition guard;
      guard.kind = Condition::Kind::atom;
      guard.location = variable.location;
      guard.atom.predicate = type;
      guard.atom.location = variable.location;
      guard.atom.arguments.push_back(Term{variable.name, variable.location});
      guards.push_back(std::move(guard));
      variable.types.clear();
    }
    return guards;
  }

  static Condition conjunction(std::vector<Condition> parts, const Location& where) {
    if (parts.size() == 1) return std::move(parts.front());
    Condition out;
    out.kind = Condition::Kind::conjunction;
    out.location = where;
    out.children = std::move(parts);
    return out;
  }

  Diagnostics& diagnostics_;
  std::unordered_set<std::string> types_;
  std::unordered_set<std::string> unary_;
};

}  // namespace

void rewrite_predicate_types(Domain& domain, Diagnostics& diagnostics) {
  PredicateTypeRewriter rewriter(domain, diagnostics);
  for (Action& action : domain.actions) {
    rewriter.condition(action.precondition);
    rewriter.effect(action.effect);
  }
  for (DerivedPredicate& derived : domain.derived_predicates) rewriter.condition(derived.body);
}

}  // namespace artiplan::pddl::detail
