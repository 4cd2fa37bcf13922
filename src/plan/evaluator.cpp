#include "plan/evaluator.hpp"

namespace artiplan::plan::detail {

const std::vector<std::uint32_t>& Evaluator::arguments(const CompiledAtom& atom) {
  key_.clear();
  for (const Term& t : atom.arguments) key_.push_back(t.variable ? binding_[t.value] : t.value);
  return key_;
}

AtomId Evaluator::find(const CompiledAtom& atom) { return atoms_.find(atom.predicate, arguments(atom)); }

bool Evaluator::holds(const CondNode& node) {
  using K = CondNode::Kind;
  switch (node.kind) {
    case K::atom: {
      if (node.atom.equality) {
        const Term& a = node.atom.arguments[0];
        const Term& b = node.atom.arguments[1];
        return (a.variable ? binding_[a.value] : a.value) == (b.variable ? binding_[b.value] : b.value);
      }
      const AtomId id = find(node.atom);
      return id != no_atom && state_.contains(id);
    }
    case K::negation:
      return !holds(node.children[0]);
    case K::conjunction:
      for (const CondNode& child : node.children)
        if (!holds(child)) return false;
      return true;
    case K::disjunction:
      for (const CondNode& child : node.children)
        if (holds(child)) return true;
      return false;
    case K::implication:
      return !holds(node.children[0]) || holds(node.children[1]);
    case K::exists: {
      bool found = false;
      enumerate(node.quantifier, [&] {
        found = true;
        return false;
      });
      return found;
    }
    case K::forall: {
      bool all = true;
      enumerate(node.quantifier, [&] {
        all = holds(node.children[0]);
        return all;
      });
      return all;
    }
  }
  return false;
}

}  // namespace artiplan::plan::detail
