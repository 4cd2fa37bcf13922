// Writes the AST back as PDDL. Short formulas stay on one line; longer ones are broken one child per line,
// so that written domains stay readable. parse(write(x)) == x for every AST the parser produces.
#include "artiplan/pddl/writer.hpp"

#include <charconv>
#include <string_view>

namespace artiplan::pddl {
namespace {

constexpr std::size_t kLineWidth = 100;

std::string number_text(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);  // shortest exact round trip
  return std::string(buffer, result.ptr);
}

std::string type_text(const std::vector<std::string>& types) {
  if (types.size() == 1) return types.front();
  std::string out = "(either";
  for (const std::string& type : types) out += " " + type;
  return out + ")";
}

// One typed list as text. Items with the same types are grouped (`a b - t`). An untyped item can only be
// written before typed ones if it is marked `- object` (otherwise it would take the later type).
std::string typed_list_text(const std::vector<TypedName>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (!out.empty()) out += ' ';
    out += items[i].name;
    const bool last_of_group = i + 1 == items.size() || items[i + 1].types != items[i].types;
    if (!last_of_group) continue;
    if (!items[i].types.empty()) {
      out += " - " + type_text(items[i].types);
    } else if (i + 1 != items.size()) {
      out += " - object";
    }
  }
  return out;
}

// Splits a declaration list into runs that can each be written as one section without `- object`
// markers: a run ends after untyped items that are followed by typed ones.
std::vector<std::vector<TypedName>> section_runs(const std::vector<TypedName>& items) {
  std::vector<std::vector<TypedName>> runs(1);
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0 && items[i - 1].types.empty() && !items[i].types.empty()) runs.emplace_back();
    runs.back().push_back(items[i]);
  }
  return runs;
}

std::string indentation(int depth) { return std::string(static_cast<std::size_t>(depth) * 2, ' '); }

std::string atom_text(const Atom& atom) {
  std::string out = "(" + atom.predicate;
  for (const Term& term : atom.arguments) out += " " + term.name;
  return out + ")";
}

std::string numeric_text(const NumericExpression& expression) {
  return expression.kind == NumericExpression::Kind::number ? number_text(expression.number)
                                                            : atom_text(expression.function);
}

// `(head prefix child child ...)`, on one line if short, else one child per line under the head.
std::string compound(const std::string& head, const std::vector<std::string>& children, int depth) {
  std::size_t length = head.size() + 2;
  for (const std::string& child : children) length += child.size() + 1;
  bool multi_line = length + static_cast<std::size_t>(depth) * 2 > kLineWidth;
  for (const std::string& child : children) multi_line = multi_line || child.find('\n') != std::string::npos;
  std::string out(1, '(');
  out += head;
  for (const std::string& child : children) {
    if (multi_line) {
      out += '\n';
      out += indentation(depth + 1);
    } else {
      out += ' ';
    }
    out += child;
  }
  return out + ")";
}

std::string condition_text(const Condition& condition, int depth) {
  std::vector<std::string> children;
  for (const Condition& child : condition.children) children.push_back(condition_text(child, depth + 1));
  switch (condition.kind) {
    case Condition::Kind::atom:
      return atom_text(condition.atom);
    case Condition::Kind::negation:
      return compound("not", children, depth);
    case Condition::Kind::conjunction:
      return compound("and", children, depth);
    case Condition::Kind::disjunction:
      return compound("or", children, depth);
    case Condition::Kind::implication:
      return compound("imply", children, depth);
    case Condition::Kind::exists:
      return compound("exists (" + typed_list_text(condition.variables) + ")", children, depth);
    case Condition::Kind::forall:
      return compound("forall (" + typed_list_text(condition.variables) + ")", children, depth);
  }
  return "(and)";
}

std::string effect_text(const Effect& effect, int depth) {
  std::vector<std::string> children;
  for (const Effect& child : effect.children) children.push_back(effect_text(child, depth + 1));
  switch (effect.kind) {
    case Effect::Kind::add:
      return atom_text(effect.atom);
    case Effect::Kind::del:
      return "(not " + atom_text(effect.atom) + ")";
    case Effect::Kind::conjunction:
      return compound("and", children, depth);
    case Effect::Kind::forall:
      return compound("forall (" + typed_list_text(effect.variables) + ")", children, depth);
    case Effect::Kind::when: {
      std::vector<std::string> parts;
      parts.push_back(effect.condition ? condition_text(*effect.condition, depth + 1) : "(and)");
      parts.insert(parts.end(), children.begin(), children.end());
      return compound("when", parts, depth);
    }
    case Effect::Kind::increase:
      return "(increase " + atom_text(effect.atom) + " " + (effect.value ? numeric_text(*effect.value) : "0") + ")";
  }
  return "(and)";
}

std::string requirements_text(const std::vector<Name>& requirements) {
  std::string out = "  (:requirements";
  for (const Name& requirement : requirements) out += " " + requirement.text;
  return out + ")\n";
}

void append_sections(std::string& out, const char* keyword, const std::vector<TypedName>& items) {
  if (items.empty()) return;
  for (const std::vector<TypedName>& run : section_runs(items)) {
    out += "  (" + std::string(keyword) + " " + typed_list_text(run) + ")\n";
  }
}

}  // namespace

std::string write_atom(const Atom& atom) { return atom_text(atom); }
std::string write_condition(const Condition& condition) { return condition_text(condition, 0); }
std::string write_effect(const Effect& effect) { return effect_text(effect, 0); }

std::string write_domain(const Domain& domain) {
  std::string out = "(define (domain " + domain.name + ")\n";
  if (!domain.requirements.empty()) out += requirements_text(domain.requirements);
  std::vector<TypedName> types;
  types.reserve(domain.types.size());
  for (const TypeDeclaration& type : domain.types) types.push_back(TypedName{type.name, type.parents, {}});
  append_sections(out, ":types", types);
  append_sections(out, ":constants", domain.constants);
  if (!domain.predicates.empty()) {
    out += "  (:predicates";
    for (const PredicateDeclaration& predicate : domain.predicates) {
      out += "\n    (" + predicate.name + (predicate.parameters.empty() ? "" : " ") +
             typed_list_text(predicate.parameters) + ")";
    }
    out += ")\n";
  }
  if (!domain.functions.empty()) {
    out += "  (:functions";
    for (const FunctionDeclaration& function : domain.functions) {
      out += "\n    (" + function.name + (function.parameters.empty() ? "" : " ") +
             typed_list_text(function.parameters) + ") - " + function.type;
    }
    out += ")\n";
  }
  for (const DerivedPredicate& derived : domain.derived_predicates) {
    out += "\n  (:derived (" + derived.predicate + (derived.parameters.empty() ? "" : " ") +
           typed_list_text(derived.parameters) + ")\n    " + condition_text(derived.body, 2) + ")\n";
  }
  for (const Action& action : domain.actions) {
    out += "\n  (:action " + action.name;
    out += "\n    :parameters (" + typed_list_text(action.parameters) + ")";
    out += "\n    :precondition " + condition_text(action.precondition, 2);
    out += "\n    :effect " + effect_text(action.effect, 2) + ")\n";
  }
  return out + ")\n";
}

std::string write_problem(const Problem& problem) {
  std::string out = "(define (problem " + problem.name + ")\n";
  if (!problem.domain_name.empty()) out += "  (:domain " + problem.domain_name + ")\n";
  if (!problem.requirements.empty()) out += requirements_text(problem.requirements);
  append_sections(out, ":objects", problem.objects);
  out += "  (:init";
  for (const Atom& fact : problem.init) out += "\n    " + atom_text(fact);
  for (const NumericFact& fact : problem.numeric_init) {
    out += "\n    (= " + atom_text(fact.function) + " " + number_text(fact.value) + ")";
  }
  out += ")\n";
  out += "  (:goal " + condition_text(problem.goal, 1) + ")\n";
  if (problem.metric) {
    out += std::string("  (:metric ") + (problem.metric->minimize ? "minimize " : "maximize ") +
           numeric_text(problem.metric->expression) + ")\n";
  }
  return out + ")\n";
}

}  // namespace artiplan::pddl
