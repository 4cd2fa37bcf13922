#include "artiplan/task/task.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace artiplan::task {

namespace {
template <typename T>
std::span<const T> slice(const std::vector<T>& data, std::uint32_t begin, std::uint32_t end) {
  return std::span<const T>(data.data() + begin, end - begin);
}
std::uint32_t narrow(std::size_t value) {
  if (value > std::numeric_limits<std::uint32_t>::max()) throw std::length_error("task too large for 32-bit ids");
  return static_cast<std::uint32_t>(value);
}
}  // namespace

OperatorView Task::op(OperatorId id) const {
  const OperatorRecord& r = operators_[id];
  return OperatorView{names_[r.name],
                      slice(arguments_, r.args_begin, r.args_end),
                      slice(literals_, r.pre_begin, r.pre_end),
                      slice(fact_lists_, r.add_begin, r.add_end),
                      slice(fact_lists_, r.del_begin, r.del_end),
                      r.first_effect,
                      r.num_effects,
                      r.cost};
}

ConditionalEffectView Task::effect(EffectId id) const {
  const EffectRecord& r = effects_[id];
  return ConditionalEffectView{slice(literals_, r.cond_begin, r.cond_end), slice(fact_lists_, r.add_begin, r.add_end),
                               slice(fact_lists_, r.del_begin, r.del_end), r.owner};
}

AxiomView Task::axiom(AxiomId id) const {
  const AxiomRecord& r = axioms_[id];
  return AxiomView{slice(literals_, r.body_begin, r.body_end), r.head, r.layer};
}

AtomView Task::atom(FactId id) const {
  const AtomRecord& r = atoms_[id];
  if (r.predicate == std::numeric_limits<std::uint32_t>::max()) return {};
  return AtomView{names_[r.predicate], slice(arguments_, r.args_begin, r.args_end)};
}

void Task::replace_initial(std::vector<FactId> true_facts) {
  std::vector<bool> seen_variable(variables_.size(), false);
  for (FactId f : true_facts) {
    if (f >= facts_.size())
      throw std::invalid_argument("initial state: fact id " + std::to_string(f) + " out of range");
    const FactInfo& info = facts_[f];
    if (info.derived) throw std::invalid_argument("initial state: " + info.name + " is derived");
    if (seen_variable[info.variable])
      throw std::invalid_argument("initial state: " + info.name + " and another fact of variable " +
                                  variables_[info.variable].name + " both hold");
    seen_variable[info.variable] = true;
  }
  for (VariableId v = 0; v < variables_.size(); ++v)
    if (!seen_variable[v] && !variables_[v].has_none_value && !variables_[v].derived)
      throw std::invalid_argument("initial state: no fact of variable " + variables_[v].name + " holds");
  std::sort(true_facts.begin(), true_facts.end());
  initial_ = std::move(true_facts);
}

std::string Task::operator_label(OperatorId id) const {
  const OperatorView o = op(id);
  std::string label = "(";
  label += o.name;
  for (const std::string& argument : o.arguments) {
    label += ' ';
    label += argument;
  }
  label += ')';
  return label;
}

// ---------------------------------------------------------------------------------------------------------------

std::uint32_t TaskBuilder::intern_name(std::string_view name) {
  auto found = std::find(name_index_.begin(), name_index_.end(), name);
  if (found != name_index_.end()) return narrow(static_cast<std::size_t>(found - name_index_.begin()));
  task_.names_.emplace_back(name);
  name_index_.clear();  // names_ may have reallocated: rebuild the views
  for (const std::string& n : task_.names_) name_index_.push_back(n);
  return narrow(task_.names_.size() - 1);
}

FactId TaskBuilder::add_fact(std::string name, std::string_view predicate, std::span<const std::string> arguments,
                             bool derived) {
  const FactId id = add_fact(std::move(name), derived);
  Task::AtomRecord& r = task_.atoms_.back();
  r.predicate = intern_name(predicate);
  r.args_begin = narrow(task_.arguments_.size());
  task_.arguments_.insert(task_.arguments_.end(), arguments.begin(), arguments.end());
  r.args_end = narrow(task_.arguments_.size());
  return id;
}

FactId TaskBuilder::add_fact(std::string name, bool derived) {
  task_.atoms_.push_back(Task::AtomRecord{std::numeric_limits<std::uint32_t>::max(), 0, 0});
  FactInfo info;
  info.name = std::move(name);
  info.derived = derived;
  info.variable = std::numeric_limits<VariableId>::max();
  task_.facts_.push_back(std::move(info));
  return narrow(task_.facts_.size() - 1);
}

VariableId TaskBuilder::add_variable(std::string name, std::vector<FactId> facts, bool has_none_value) {
  const VariableId id = narrow(task_.variables_.size());
  bool derived = false;
  for (std::uint32_t value = 0; value < facts.size(); ++value) {
    const FactId f = facts[value];
    if (f >= task_.facts_.size()) throw std::logic_error("variable " + name + " names an unknown fact");
    FactInfo& info = task_.facts_[f];
    if (info.variable != std::numeric_limits<VariableId>::max())
      throw std::logic_error("fact " + info.name + " is in two variables");
    info.variable = id;
    info.value = value;
    derived = derived || info.derived;
  }
  Variable variable;
  variable.name = std::move(name);
  variable.facts = std::move(facts);
  variable.has_none_value = has_none_value;
  variable.derived = derived;
  task_.variables_.push_back(std::move(variable));
  return id;
}

OperatorId TaskBuilder::begin_operator(std::string_view name, std::vector<std::string> arguments, std::int64_t cost) {
  const std::uint32_t name_id = intern_name(name);
  Task::OperatorRecord r{};
  r.name = name_id;
  r.args_begin = narrow(task_.arguments_.size());
  for (std::string& a : arguments) task_.arguments_.push_back(std::move(a));
  r.args_end = narrow(task_.arguments_.size());
  r.pre_begin = r.pre_end = narrow(task_.literals_.size());
  r.add_begin = r.add_end = narrow(task_.fact_lists_.size());
  r.del_begin = r.del_end = r.add_end;
  r.first_effect = narrow(task_.effects_.size());
  r.num_effects = 0;
  r.cost = cost;
  task_.operators_.push_back(r);
  open_operator_ = true;
  // Adds are collected first and deletes after them; add_effect keeps both ranges contiguous.
  return narrow(task_.operators_.size() - 1);
}

void TaskBuilder::add_precondition(Literal literal) {
  if (!open_operator_) throw std::logic_error("add_precondition without begin_operator");
  Task::OperatorRecord& r = task_.operators_.back();
  if (r.pre_end != task_.literals_.size()) throw std::logic_error("preconditions must be added before effects");
  task_.literals_.push_back(literal);
  ++r.pre_end;
  if (!literal.positive) task_.has_negative_conditions_ = true;
}

void TaskBuilder::add_effect(FactId fact, bool is_add) {
  if (!open_operator_) throw std::logic_error("add_effect without begin_operator");
  Task::OperatorRecord& r = task_.operators_.back();
  if (r.num_effects != 0) throw std::logic_error("unconditional effects must come before conditional ones");
  if (is_add) {
    if (r.del_end != r.del_begin) throw std::logic_error("adds must be added before deletes");
    task_.fact_lists_.push_back(fact);
    ++r.add_end;
    r.del_begin = r.del_end = r.add_end;
  } else {
    task_.fact_lists_.push_back(fact);
    ++r.del_end;
  }
}

void TaskBuilder::add_conditional_effect(std::span<const Literal> condition, std::span<const FactId> add,
                                         std::span<const FactId> del) {
  if (!open_operator_) throw std::logic_error("add_conditional_effect without begin_operator");
  Task::OperatorRecord& r = task_.operators_.back();
  Task::EffectRecord e{};
  e.cond_begin = narrow(task_.literals_.size());
  for (const Literal& l : condition) {
    task_.literals_.push_back(l);
    if (!l.positive) task_.has_negative_conditions_ = true;
  }
  e.cond_end = narrow(task_.literals_.size());
  e.add_begin = narrow(task_.fact_lists_.size());
  task_.fact_lists_.insert(task_.fact_lists_.end(), add.begin(), add.end());
  e.add_end = e.del_begin = narrow(task_.fact_lists_.size());
  task_.fact_lists_.insert(task_.fact_lists_.end(), del.begin(), del.end());
  e.del_end = narrow(task_.fact_lists_.size());
  e.owner = narrow(task_.operators_.size() - 1);
  task_.effects_.push_back(e);
  ++r.num_effects;
}

void TaskBuilder::add_axiom(FactId head, std::span<const Literal> body, std::uint32_t layer) {
  Task::AxiomRecord a{};
  a.body_begin = narrow(task_.literals_.size());
  for (const Literal& l : body) {
    task_.literals_.push_back(l);
    if (!l.positive) task_.has_negative_conditions_ = true;
  }
  a.body_end = narrow(task_.literals_.size());
  a.head = head;
  a.layer = layer;
  task_.axioms_.push_back(a);
  task_.num_axiom_layers_ = std::max(task_.num_axiom_layers_, layer + 1);
}

void TaskBuilder::set_initial(std::vector<FactId> true_facts) {
  task_.initial_ = std::move(true_facts);
}
void TaskBuilder::set_goal(std::vector<Literal> goal) {
  for (const Literal& l : goal)
    if (!l.positive) task_.has_negative_conditions_ = true;
  task_.goal_ = std::move(goal);
}
void TaskBuilder::set_action_costs(bool uses_costs) {
  task_.has_action_costs_ = uses_costs;
}
void TaskBuilder::set_names(std::string domain, std::string problem) {
  task_.domain_name_ = std::move(domain);
  task_.problem_name_ = std::move(problem);
}

Task TaskBuilder::finish() {
  const std::size_t n = task_.facts_.size();
  auto check = [n](FactId f, const char* what) {
    if (f >= n) throw std::logic_error(std::string("task: ") + what + " names fact id out of range");
  };
  for (const Literal& l : task_.literals_) check(l.fact, "a condition");
  for (FactId f : task_.fact_lists_) check(f, "an effect");
  for (FactId f : task_.initial_) check(f, "the initial state");
  for (const Literal& l : task_.goal_) check(l.fact, "the goal");
  for (const Task::AxiomRecord& a : task_.axioms_) {
    check(a.head, "an axiom head");
    if (!task_.facts_[a.head].derived)
      throw std::logic_error("axiom head " + task_.facts_[a.head].name + " is not derived");
  }
  for (FactId f = 0; f < n; ++f) {
    if (task_.facts_[f].variable == std::numeric_limits<VariableId>::max())
      add_variable(task_.facts_[f].name, {f}, /*has_none_value=*/true);
  }
  open_operator_ = false;
  name_index_.clear();
  Task done = std::move(task_);
  task_ = Task{};
  return done;
}

}  // namespace artiplan::task
