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
  const std::uint32_t expanded = value_map_prefix_[r.maps_end] - value_map_prefix_[r.maps_begin];
  return OperatorView{names_[r.name],
                      slice(arguments_, r.args_begin, r.args_end),
                      slice(literals_, r.pre_begin, r.pre_end),
                      slice(fact_lists_, r.add_begin, r.add_end),
                      slice(fact_lists_, r.del_begin, r.del_end),
                      r.first_effect,
                      r.num_explicit + expanded,
                      r.num_explicit,
                      slice(value_map_effects_, r.maps_begin, r.maps_end),
                      r.cost};
}

ConditionalEffectView Task::effect(EffectId id) const {
  const auto owner = static_cast<OperatorId>(std::upper_bound(effect_starts_.begin(), effect_starts_.end(), id) -
                                             effect_starts_.begin() - 1);
  const OperatorRecord& o = operators_[owner];
  std::uint32_t k = id - o.first_effect;
  if (k < o.num_explicit) {
    const EffectRecord& r = effects_[o.explicit_begin + k];
    return ConditionalEffectView{slice(literals_, r.cond_begin, r.cond_end), slice(fact_lists_, r.add_begin, r.add_end),
                                 slice(fact_lists_, r.del_begin, r.del_end), owner};
  }
  // The k-th changed value over the operator's value-map entries, in order.
  k -= o.num_explicit;
  const std::uint32_t target = value_map_prefix_[o.maps_begin] + k;
  const auto first = value_map_prefix_.begin() + o.maps_begin;
  const auto entry = static_cast<std::size_t>(
      std::upper_bound(first, value_map_prefix_.begin() + o.maps_end + 1, target) - value_map_prefix_.begin() - 1);
  const ValueMapEffect& e = value_map_effects_[entry];
  const ValueMapRecord& map = value_maps_[e.map];
  const std::uint32_t from = value_map_changed_[map.changed_begin + (target - value_map_prefix_[entry])];
  const std::uint32_t to = value_map_tables_[map.table_begin + from];
  const Variable& variable = variables_[e.variable];
  return ConditionalEffectView{std::span<const Literal>(&fact_literals_[variable.facts[from]], 1),
                               std::span<const FactId>(&variable.facts[to], 1),
                               std::span<const FactId>(&variable.facts[from], 1), owner};
}

std::span<const std::uint32_t> Task::value_map(ValueMapId id) const {
  const ValueMapRecord& r = value_maps_[id];
  return std::span<const std::uint32_t>(value_map_tables_.data() + r.table_begin, r.size);
}

std::size_t Task::memory_bytes() const {
  auto bytes = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  std::size_t total = sizeof(Task) + bytes(facts_) + bytes(atoms_) + bytes(variables_) + bytes(names_) +
                      bytes(arguments_) + bytes(literals_) + bytes(fact_lists_) + bytes(operators_) + bytes(effects_) +
                      bytes(axioms_) + bytes(value_maps_) + bytes(value_map_tables_) + bytes(value_map_changed_) +
                      bytes(value_map_effects_) + bytes(value_map_prefix_) + bytes(fact_literals_) +
                      bytes(effect_starts_) + bytes(initial_) + bytes(goal_);
  for (const FactInfo& f : facts_) total += f.name.capacity();
  for (const Variable& v : variables_) total += v.name.capacity() + bytes(v.facts);
  for (const std::string& s : names_) total += s.capacity();
  for (const std::string& s : arguments_) total += s.capacity();
  return total;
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

void TaskBuilder::reserve(std::size_t facts, std::size_t operators, std::size_t operator_arguments,
                          std::size_t literals, std::size_t fact_list_entries) {
  task_.facts_.reserve(facts);
  task_.atoms_.reserve(facts);
  task_.operators_.reserve(operators);
  task_.arguments_.reserve(operator_arguments);
  task_.literals_.reserve(literals);
  task_.fact_lists_.reserve(fact_list_entries);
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
  r.first_effect = 0;
  r.explicit_begin = narrow(task_.effects_.size());
  r.num_explicit = 0;
  r.maps_begin = r.maps_end = 0;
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
  if (r.num_explicit != 0) throw std::logic_error("unconditional effects must come before conditional ones");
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
  ++r.num_explicit;
}

std::size_t TaskBuilder::VectorHash::operator()(const std::vector<std::uint32_t>& v) const noexcept {
  std::uint64_t h = 0x9e3779b97f4a7c15ULL ^ v.size();
  for (std::uint32_t x : v) {
    h = (h ^ x) * 0xbf58476d1ce4e5b9ULL;
    h ^= h >> 31;
  }
  h = (h ^ (h >> 30)) * 0x94d049bb133111ebULL;
  return static_cast<std::size_t>(h ^ (h >> 31));
}

ValueMapId TaskBuilder::add_value_map(std::span<const std::uint32_t> to) {
  std::vector<std::uint32_t> key(to.begin(), to.end());
  const auto [it, fresh] = map_index_.try_emplace(std::move(key), narrow(task_.value_maps_.size()));
  if (!fresh) return it->second;
  Task::ValueMapRecord r{};
  r.table_begin = narrow(task_.value_map_tables_.size());
  r.size = narrow(to.size());
  task_.value_map_tables_.insert(task_.value_map_tables_.end(), to.begin(), to.end());
  r.changed_begin = narrow(task_.value_map_changed_.size());
  for (std::uint32_t a = 0; a < to.size(); ++a)
    if (to[a] != a) task_.value_map_changed_.push_back(a);
  r.changed_end = narrow(task_.value_map_changed_.size());
  task_.value_maps_.push_back(r);
  return it->second;
}

void TaskBuilder::set_value_maps(std::span<const ValueMapEffect> entries) {
  if (!open_operator_) throw std::logic_error("set_value_maps without begin_operator");
  Task::OperatorRecord& r = task_.operators_.back();
  if (r.maps_end != r.maps_begin) throw std::logic_error("set_value_maps called twice for one operator");
  if (entries.empty()) return;
  task_.num_value_map_effects_ += entries.size();
  if (task_.value_map_prefix_.empty()) task_.value_map_prefix_.push_back(0);
  std::vector<std::uint32_t> key;
  key.reserve(entries.size() * 2);
  for (const ValueMapEffect& e : entries) {
    if (e.map >= task_.value_maps_.size()) throw std::logic_error("value map id out of range");
    key.push_back(e.variable);
    key.push_back(e.map);
  }
  const auto [it, fresh] = list_index_.try_emplace(std::move(key), narrow(task_.value_map_effects_.size()));
  r.maps_begin = it->second;
  r.maps_end = narrow(it->second + entries.size());
  if (!fresh) return;
  ++task_.num_value_map_lists_;
  for (const ValueMapEffect& e : entries) {
    const Task::ValueMapRecord& map = task_.value_maps_[e.map];
    task_.value_map_effects_.push_back(e);
    task_.value_map_prefix_.push_back(task_.value_map_prefix_.back() + (map.changed_end - map.changed_begin));
  }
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
  for (const ValueMapEffect& e : task_.value_map_effects_) {
    if (e.variable >= task_.variables_.size())
      throw std::logic_error("task: a value map names a variable out of range");
    const Variable& variable = task_.variables_[e.variable];
    const std::span<const std::uint32_t> to = task_.value_map(e.map);
    if (variable.derived || to.size() != variable.domain_size())
      throw std::logic_error("task: a value map does not fit variable " + variable.name);
    for (std::uint32_t a = 0; a < to.size(); ++a)
      if (a < variable.facts.size() ? to[a] >= variable.facts.size() : to[a] != a)
        throw std::logic_error("task: a value map of variable " + variable.name + " leaves or enters its none value");
  }
  if (task_.value_map_prefix_.empty()) task_.value_map_prefix_.push_back(0);
  task_.fact_literals_.resize(n);
  for (FactId f = 0; f < n; ++f) task_.fact_literals_[f] = Literal{f, true};
  // Effect ids: each operator's explicit effects, then the expansion of its value maps.
  std::size_t next_effect = 0;
  task_.effect_starts_.resize(task_.operators_.size());
  for (std::size_t o = 0; o < task_.operators_.size(); ++o) {
    Task::OperatorRecord& r = task_.operators_[o];
    r.first_effect = narrow(next_effect);
    task_.effect_starts_[o] = r.first_effect;
    next_effect += r.num_explicit + (task_.value_map_prefix_[r.maps_end] - task_.value_map_prefix_[r.maps_begin]);
  }
  task_.num_effect_ids_ = narrow(next_effect);
  open_operator_ = false;
  map_index_.clear();
  list_index_.clear();
  name_index_.clear();
  Task done = std::move(task_);
  task_ = Task{};
  return done;
}

}  // namespace artiplan::task
