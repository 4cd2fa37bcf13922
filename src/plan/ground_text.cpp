#include "plan/ground_text.hpp"

namespace artiplan::plan::detail {

std::string atom_text(const ValidationModel& task, const GroundAtomTable& atoms, AtomId id) {
  std::string text = "(" + task.predicates[atoms.predicate(id)].name;
  for (std::uint32_t o : atoms.arguments(id)) text += " " + task.objects->name(o);
  return text + ")";
}

GroundPrinter::GroundPrinter(const ValidationModel& task, const SlotNames& names, std::vector<ObjectId>& binding,
                             std::size_t bound_slots)
    : task_(task), names_(names), binding_(binding), bound_(names.size(), false) {
  for (std::size_t i = 0; i < bound_slots && i < bound_.size(); ++i) bound_[i] = true;
}

std::string GroundPrinter::term(const Term& t) const {
  if (!t.variable) return task_.objects->name(t.value);
  if (bound_[t.value]) return task_.objects->name(binding_[t.value]);
  return names_[t.value];
}

std::string GroundPrinter::text(const CompiledAtom& atom) const {
  std::string text = "(" + (atom.equality ? std::string("=") : task_.predicates[atom.predicate].name);
  for (const Term& t : atom.arguments) text += " " + term(t);
  return text + ")";
}

std::string GroundPrinter::variables(const Quantifier& q) const {
  std::string text = "(";
  for (std::size_t i = 0; i < q.variables.size(); ++i) {
    if (i > 0) text += " ";
    text += names_[q.variables[i].slot];
    if (!q.variables[i].type.empty()) text += " - " + q.variables[i].type;
  }
  return text + ")";
}

std::string GroundPrinter::filters(const Quantifier& q) const {
  if (q.filters.size() == 1) return text(q.filters[0]);
  std::string text = "(and";
  for (const CondNode& f : q.filters) text += " " + this->text(f);
  return text + ")";
}

std::string GroundPrinter::text(const CondNode& node) const {
  using K = CondNode::Kind;
  const auto list = [&](const char* head) {
    std::string text = std::string("(") + head;
    for (const CondNode& child : node.children) text += " " + this->text(child);
    return text + ")";
  };
  switch (node.kind) {
    case K::atom:
      return text(node.atom);
    case K::negation:
      return list("not");
    case K::conjunction:
      return list("and");
    case K::disjunction:
      return list("or");
    case K::implication:
      return list("imply");
    case K::exists:
      return "(exists " + variables(node.quantifier) + " " + filters(node.quantifier) + ")";
    case K::forall:
      if (node.quantifier.filters.empty())
        return "(forall " + variables(node.quantifier) + " " + text(node.children[0]) + ")";
      return "(forall " + variables(node.quantifier) + " (imply " + filters(node.quantifier) + " " +
             text(node.children[0]) + "))";
  }
  return "";
}

GroundPrinter::Explanation GroundPrinter::explain(const CondNode& node, Evaluator& evaluator) {
  using K = CondNode::Kind;
  switch (node.kind) {
    case K::conjunction:
      for (const CondNode& child : node.children)
        if (!evaluator.holds(child)) return explain(child, evaluator);
      break;
    case K::implication:
      return explain(node.children[1], evaluator);  // false: the antecedent holds, the consequent not
    case K::forall: {
      // Find the first binding that breaks it and explain the leaf under that binding.
      const Quantifier& q = node.quantifier;
      const bool stopped = !evaluator.enumerate(q, [&] { return evaluator.holds(node.children[0]); });
      if (!stopped) break;
      for (const QuantifiedVariable& v : q.variables) bound_[v.slot] = true;
      Explanation inner = explain(node.children[0], evaluator);
      std::string binding;
      for (const QuantifiedVariable& v : q.variables) {
        if (!binding.empty()) binding += ", ";
        binding += names_[v.slot] + " = " + task_.objects->name(binding_[v.slot]);
        bound_[v.slot] = false;
      }
      if (!inner.binding.empty()) binding += ", " + inner.binding;
      return {inner.condition, binding};
    }
    default:
      break;
  }
  return {text(node), ""};
}

}  // namespace artiplan::plan::detail
