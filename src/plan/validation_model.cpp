// Compiling the lifted AST into the ValidationModel: names to ids, variables to slots, quantifier conjuncts
// ordered by the first point at which they can be checked.

#include "plan/validation_model.hpp"

#include <algorithm>
#include <utility>

#include "plan/stratification.hpp"

namespace artiplan::plan::detail {

namespace {

class Compiler {
 public:
  Compiler(const pddl::Domain& domain, const pddl::Problem& problem, ValidationModel& task)
      : domain_(domain), problem_(problem), task_(task) {}

  bool run(CompileError& error);

 private:
  struct Failed {};  // unwinds out of a failed compilation; caught in run()

  [[noreturn]] void fail(std::string message, bool unsupported = false) {
    error_.message = context_.empty() ? std::move(message) : context_ + ": " + message;
    error_.unsupported = unsupported;
    throw Failed{};
  }

  void declare_predicates();
  void compile_actions();
  void compile_rules();
  void compile_goal();
  void compile_init();

  // A unit (action, rule, goal) owns slots 0..n-1 of the binding array.
  void begin_unit(SlotNames* names) {
    scope_.clear();
    slot_names_ = names;
    slot_names_->clear();
  }
  void end_unit() { task_.max_slots = std::max(task_.max_slots, slot_names_->size()); }
  QuantifiedVariable bind(const pddl::TypedName& variable);
  void unbind(std::size_t count) { scope_.resize(scope_.size() - count); }

  std::uint32_t predicate_id(const std::string& name);
  Term term(const pddl::Term& t);
  CompiledAtom atom(const pddl::Atom& a);
  CompiledAtom function_term(const pddl::Atom& a);
  CondNode condition(const pddl::Condition& c);
  void conjuncts(const pddl::Condition& c, std::vector<CondNode>& out);
  Quantifier quantifier(const std::vector<pddl::TypedName>& variables, const pddl::Condition* filters,
                        std::size_t* bound_count);
  void order_filters(Quantifier& q);
  EffNode effect(const pddl::Effect& e);

  const pddl::Domain& domain_;
  const pddl::Problem& problem_;
  ValidationModel& task_;
  CompileError error_;
  std::string context_;
  std::vector<std::pair<std::string, Slot>> scope_;
  SlotNames* slot_names_ = nullptr;
};

void collect_slots(const CondNode& node, std::vector<Slot>& out) {
  for (const Term& t : node.atom.arguments)
    if (t.variable) out.push_back(t.value);
  for (const CondNode& child : node.children) collect_slots(child, out);
  for (const CondNode& filter : node.quantifier.filters) collect_slots(filter, out);
}

bool Compiler::run(CompileError& error) {
  try {
    task_.objects.emplace(domain_, problem_);
    declare_predicates();
    compile_actions();
    compile_rules();
    compile_goal();
    compile_init();
  } catch (const Failed&) {
    error = error_;
    return false;
  }
  return true;
}

void Compiler::declare_predicates() {
  for (const pddl::PredicateDeclaration& p : domain_.predicates) {
    const std::uint32_t id = predicate_id(p.name);
    task_.predicates[id].arity = static_cast<int>(p.parameters.size());
  }
  for (const pddl::DerivedPredicate& d : domain_.derived_predicates) {
    const std::uint32_t id = predicate_id(d.predicate);
    task_.predicates[id].derived = true;
    if (task_.predicates[id].arity < 0) task_.predicates[id].arity = static_cast<int>(d.parameters.size());
  }
  for (const pddl::FunctionDeclaration& f : domain_.functions) {
    if (task_.function_ids.emplace(f.name, static_cast<std::uint32_t>(task_.function_names.size())).second) task_.function_names.push_back(f.name);
  }
}

std::uint32_t Compiler::predicate_id(const std::string& name) {
  const auto [it, inserted] = task_.predicate_ids.emplace(name, static_cast<std::uint32_t>(task_.predicates.size()));
  if (inserted) task_.predicates.push_back(PredicateInfo{name});
  return it->second;
}

QuantifiedVariable Compiler::bind(const pddl::TypedName& variable) {
  const auto slot = static_cast<Slot>(slot_names_->size());
  slot_names_->push_back(variable.name);
  scope_.emplace_back(variable.name, slot);
  std::string type;
  if (variable.types.size() == 1) type = variable.types[0];
  if (variable.types.size() > 1) {
    type = "(either";
    for (const std::string& t : variable.types) type += " " + t;
    type += ")";
  }
  return QuantifiedVariable{slot, task_.objects->objects_of(variable.types), std::move(type)};
}

Term Compiler::term(const pddl::Term& t) {
  if (t.is_variable()) {
    for (auto it = scope_.rbegin(); it != scope_.rend(); ++it)
      if (it->first == t.name) return Term{it->second, true};
    fail("variable " + t.name + " is not bound by a parameter or quantifier");
  }
  const std::optional<ObjectId> object = task_.objects->find(t.name);
  if (!object) fail("unknown constant " + t.name);
  return Term{*object, false};
}

CompiledAtom Compiler::atom(const pddl::Atom& a) {
  CompiledAtom result;
  if (a.predicate == "=") {
    if (a.arguments.size() != 2) fail("equality takes 2 arguments, not " + std::to_string(a.arguments.size()));
    result.equality = true;
  } else {
    result.predicate = predicate_id(a.predicate);
    const int arity = task_.predicates[result.predicate].arity;
    if (arity >= 0 && static_cast<std::size_t>(arity) != a.arguments.size())
      fail("(" + a.predicate + " ...) has " + std::to_string(a.arguments.size()) + " arguments, but " + a.predicate +
           " takes " + std::to_string(arity));
  }
  for (const pddl::Term& t : a.arguments) result.arguments.push_back(term(t));
  return result;
}

CompiledAtom Compiler::function_term(const pddl::Atom& a) {
  CompiledAtom result;
  const auto [it, inserted] =
      task_.function_ids.emplace(a.predicate, static_cast<std::uint32_t>(task_.function_names.size()));
  if (inserted) task_.function_names.push_back(a.predicate);
  result.predicate = it->second;
  for (const pddl::Term& t : a.arguments) result.arguments.push_back(term(t));
  return result;
}

void Compiler::conjuncts(const pddl::Condition& c, std::vector<CondNode>& out) {
  if (c.kind == pddl::Condition::Kind::conjunction) {
    for (const pddl::Condition& child : c.children) conjuncts(child, out);
  } else {
    out.push_back(condition(c));
  }
}

void Compiler::order_filters(Quantifier& q) {
  std::vector<std::pair<std::uint32_t, std::size_t>> levels;  // (level, original index)
  std::vector<Slot> used;
  for (std::size_t i = 0; i < q.filters.size(); ++i) {
    used.clear();
    collect_slots(q.filters[i], used);
    std::uint32_t level = 0;
    for (std::uint32_t v = 0; v < q.variables.size(); ++v)
      if (std::find(used.begin(), used.end(), q.variables[v].slot) != used.end()) level = v + 1;
    levels.emplace_back(level, i);
  }
  std::stable_sort(levels.begin(), levels.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<CondNode> sorted;
  sorted.reserve(q.filters.size());
  for (const auto& [level, index] : levels) sorted.push_back(std::move(q.filters[index]));
  q.filters = std::move(sorted);
  q.level_begin.assign(q.variables.size() + 2, 0);
  for (std::uint32_t d = 0; d <= q.variables.size() + 1; ++d)
    q.level_begin[d] = static_cast<std::uint32_t>(
        std::count_if(levels.begin(), levels.end(), [d](const auto& l) { return l.first < d; }));
}

// Binds `variables` (left bound: the caller unbinds `*bound_count` after compiling what they scope over)
// and compiles the conjuncts of `filters` as level-ordered filters.
Quantifier Compiler::quantifier(const std::vector<pddl::TypedName>& variables, const pddl::Condition* filters,
                                std::size_t* bound_count) {
  Quantifier q;
  for (const pddl::TypedName& v : variables) q.variables.push_back(bind(v));
  *bound_count = variables.size();
  if (filters != nullptr) conjuncts(*filters, q.filters);
  order_filters(q);
  return q;
}

CondNode Compiler::condition(const pddl::Condition& c) {
  using K = pddl::Condition::Kind;
  CondNode node;
  const auto need = [&](std::size_t n) {
    if (c.children.size() != n) fail("malformed condition: expected " + std::to_string(n) + " operand(s)");
  };
  switch (c.kind) {
    case K::atom:
      node.kind = CondNode::Kind::atom;
      node.atom = atom(c.atom);
      break;
    case K::negation:
      need(1);
      node.kind = CondNode::Kind::negation;
      node.children.push_back(condition(c.children[0]));
      break;
    case K::conjunction:
    case K::disjunction:
      node.kind = c.kind == K::conjunction ? CondNode::Kind::conjunction : CondNode::Kind::disjunction;
      for (const pddl::Condition& child : c.children) node.children.push_back(condition(child));
      break;
    case K::implication:
      need(2);
      node.kind = CondNode::Kind::implication;
      node.children.push_back(condition(c.children[0]));
      node.children.push_back(condition(c.children[1]));
      break;
    case K::exists: {
      need(1);
      node.kind = CondNode::Kind::exists;
      std::size_t bound = 0;
      node.quantifier = quantifier(c.variables, &c.children[0], &bound);
      unbind(bound);
      break;
    }
    case K::forall: {
      need(1);
      node.kind = CondNode::Kind::forall;
      const pddl::Condition& body = c.children[0];
      // (forall vars (imply A B)): A's conjuncts prune the enumeration, B must hold where they do.
      const bool implication = body.kind == K::implication && body.children.size() == 2;
      std::size_t bound = 0;
      node.quantifier = quantifier(c.variables, implication ? &body.children[0] : nullptr, &bound);
      node.children.push_back(condition(implication ? body.children[1] : body));
      unbind(bound);
      break;
    }
  }
  return node;
}

EffNode Compiler::effect(const pddl::Effect& e) {
  using K = pddl::Effect::Kind;
  EffNode node;
  const auto need = [&](std::size_t n) {
    if (e.children.size() != n) fail("malformed effect: expected " + std::to_string(n) + " sub-effect(s)");
  };
  switch (e.kind) {
    case K::add:
    case K::del:
      node.kind = e.kind == K::add ? EffNode::Kind::add : EffNode::Kind::del;
      if (e.atom.predicate == "=") fail("an effect cannot change equality");
      node.atom = atom(e.atom);
      if (task_.predicates[node.atom.predicate].derived)
        fail("an effect changes the derived predicate " + e.atom.predicate);
      break;
    case K::conjunction:
      node.kind = EffNode::Kind::conjunction;
      for (const pddl::Effect& child : e.children) node.children.push_back(effect(child));
      break;
    case K::forall: {
      need(1);
      node.kind = EffNode::Kind::forall;
      const pddl::Effect& body = e.children[0];
      // (forall vars (when C E)): C's conjuncts prune the enumeration.
      const bool when = body.kind == K::when && body.condition.has_value() && body.children.size() == 1;
      std::size_t bound = 0;
      node.quantifier = quantifier(e.variables, when ? &*body.condition : nullptr, &bound);
      node.children.push_back(effect(when ? body.children[0] : body));
      unbind(bound);
      break;
    }
    case K::when: {
      need(1);
      if (!e.condition) fail("malformed effect: when without a condition");
      node.kind = EffNode::Kind::when;
      std::size_t bound = 0;
      node.quantifier = quantifier({}, &*e.condition, &bound);
      node.children.push_back(effect(e.children[0]));
      break;
    }
    case K::increase:
      node.kind = EffNode::Kind::increase;
      if (e.atom.predicate != "total-cost" || !e.atom.arguments.empty())
        fail("only (increase (total-cost) ...) is supported, not (increase (" + e.atom.predicate + " ...) ...)", true);
      if (!e.value) fail("malformed effect: increase without a value");
      if (e.value->kind == pddl::NumericExpression::Kind::number) {
        node.value.is_number = true;
        node.value.number = e.value->number;
      } else {
        node.value.is_number = false;
        node.value.function = function_term(e.value->function);
      }
      break;
  }
  return node;
}

void Compiler::compile_actions() {
  for (const pddl::Action& a : domain_.actions) {
    context_ = "action " + a.name;
    CompiledAction action;
    action.name = a.name;
    action.parameters = a.parameters;
    begin_unit(&action.slot_names);
    for (const pddl::TypedName& p : a.parameters) bind(p);
    action.precondition = condition(a.precondition);
    action.effect = effect(a.effect);
    end_unit();
    if (!task_.action_ids.emplace(a.name, static_cast<std::uint32_t>(task_.actions.size())).second)
      fail("declared twice");
    task_.actions.push_back(std::move(action));
  }
  context_.clear();
}

void Compiler::compile_rules() {
  std::string why;
  std::vector<std::uint32_t> strata;
  if (!stratify(domain_, strata, why)) fail(why);
  for (std::size_t i = 0; i < domain_.derived_predicates.size(); ++i) {
    const pddl::DerivedPredicate& d = domain_.derived_predicates[i];
    context_ = "derived predicate " + d.predicate;
    CompiledRule rule;
    rule.head = predicate_id(d.predicate);
    task_.predicates[rule.head].stratum = strata[i];
    task_.strata = std::max(task_.strata, strata[i] + 1);
    if (task_.predicates[rule.head].arity != static_cast<int>(d.parameters.size()))
      fail("the rule has " + std::to_string(d.parameters.size()) + " parameters, the predicate " +
           std::to_string(task_.predicates[rule.head].arity));
    begin_unit(&rule.slot_names);
    std::size_t bound = 0;
    rule.body = quantifier(d.parameters, &d.body, &bound);
    end_unit();
    task_.rules.push_back(std::move(rule));
  }
  std::stable_sort(task_.rules.begin(), task_.rules.end(), [&](const CompiledRule& a, const CompiledRule& b) {
    return task_.predicates[a.head].stratum < task_.predicates[b.head].stratum;
  });
  context_.clear();
}

void Compiler::compile_goal() {
  context_ = "goal";
  begin_unit(&task_.goal_slot_names);
  task_.goal = condition(problem_.goal);
  end_unit();
  context_.clear();
}

void Compiler::compile_init() {
  context_ = "init";
  for (const pddl::Atom& a : problem_.init) {
    if (a.predicate == "=") continue;  // equality is built in
    const std::uint32_t p = predicate_id(a.predicate);
    if (task_.predicates[p].derived) fail("(" + a.predicate + " ...) is a derived predicate and cannot be set");
    const int arity = task_.predicates[p].arity;
    if (arity >= 0 && static_cast<std::size_t>(arity) != a.arguments.size())
      fail("(" + a.predicate + " ...) has " + std::to_string(a.arguments.size()) + " arguments, but " + a.predicate +
           " takes " + std::to_string(arity));
    std::vector<ObjectId> arguments;
    for (const pddl::Term& t : a.arguments) {
      const std::optional<ObjectId> o = task_.objects->find(t.name);
      if (!o) fail("unknown object " + t.name + " in (" + a.predicate + " ...)");
      arguments.push_back(*o);
    }
    task_.init.emplace_back(p, std::move(arguments));
  }
  for (const pddl::NumericFact& f : problem_.numeric_init) {
    if (f.function.predicate == "total-cost" && f.function.arguments.empty()) {
      task_.initial_total_cost = f.value;
      continue;
    }
    const auto [it, inserted] =
        task_.function_ids.emplace(f.function.predicate, static_cast<std::uint32_t>(task_.function_names.size()));
    if (inserted) task_.function_names.push_back(f.function.predicate);
    std::vector<ObjectId> arguments;
    for (const pddl::Term& t : f.function.arguments) {
      const std::optional<ObjectId> o = task_.objects->find(t.name);
      if (!o) fail("unknown object " + t.name + " in (" + f.function.predicate + " ...)");
      arguments.push_back(*o);
    }
    const AtomId id = task_.fluents.intern(it->second, arguments);
    if (task_.fluent_values.size() <= id) task_.fluent_values.resize(id + 1, 0);
    task_.fluent_values[id] = f.value;
  }
  context_ = "metric";
  if (problem_.metric) {
    const pddl::NumericExpression& m = problem_.metric->expression;
    if (m.kind != pddl::NumericExpression::Kind::function || m.function.predicate != "total-cost" ||
        !m.function.arguments.empty())
      fail("only the metric (total-cost) is supported", true);
    task_.has_metric = true;
  }
  context_.clear();
}

}  // namespace

bool compile_validation_model(const pddl::Domain& domain, const pddl::Problem& problem, ValidationModel& task,
                              CompileError& error) {
  return Compiler(domain, problem, task).run(error);
}

}  // namespace artiplan::plan::detail
