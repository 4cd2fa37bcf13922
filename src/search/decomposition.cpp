#include "search/decomposition.hpp"

#include <algorithm>
#include <chrono>
#include <numeric>

namespace artiplan::search::detail {

namespace {

class UnionFind {
 public:
  explicit UnionFind(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0U); }
  std::uint32_t find(std::uint32_t x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void unite(std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }

 private:
  std::vector<std::uint32_t> parent_;
};

/// Forwards progress and messages; the whole plan is reported once, by the caller.
class PartObserver final : public Observer {
 public:
  explicit PartObserver(Observer* outer) : outer_(outer) {}
  void on_progress(const Statistics& s) override {
    if (outer_ != nullptr) outer_->on_progress(s);
  }
  void on_message(const std::string& text) override {
    if (outer_ != nullptr) outer_->on_message(text);
  }

 private:
  Observer* outer_;
};

struct Part {
  std::vector<task::VariableId> variables;
  std::vector<task::OperatorId> operators;
  std::vector<task::AxiomId> axioms;
  std::vector<std::uint32_t> goal_literals;  // indices into the task's goal, in its order
};

/// The part as a task of its own; `fact_map` (all -1 on entry) maps the task's facts to the part's.
task::Task build_part(const task::Task& task, const Part& part, const std::vector<bool>& initially_true,
                      std::vector<task::FactId>& fact_map) {
  task::TaskBuilder builder;
  for (task::VariableId v : part.variables)
    for (task::FactId f : task.variable(v).facts)
      fact_map[f] =
          builder.add_fact(task.fact(f).name, task.atom(f).predicate, task.atom(f).arguments, task.fact(f).derived);
  for (task::VariableId v : part.variables) {
    const task::Variable& var = task.variable(v);
    std::vector<task::FactId> facts;
    for (task::FactId f : var.facts) facts.push_back(fact_map[f]);
    builder.add_variable(var.name, std::move(facts), var.has_none_value);
  }
  auto literals = [&](std::span<const task::Literal> in) {
    std::vector<task::Literal> out;
    for (const task::Literal& l : in) out.push_back({fact_map[l.fact], l.positive});
    return out;
  };
  auto facts = [&](std::span<const task::FactId> in) {
    std::vector<task::FactId> out;
    for (task::FactId f : in) out.push_back(fact_map[f]);
    return out;
  };
  for (task::OperatorId o : part.operators) {
    const task::OperatorView op = task.op(o);
    builder.begin_operator(op.name, std::vector<std::string>(op.arguments.begin(), op.arguments.end()), op.cost);
    for (const task::Literal& l : literals(op.precondition)) builder.add_precondition(l);
    for (task::FactId f : facts(op.add)) builder.add_effect(f, true);
    for (task::FactId f : facts(op.del)) builder.add_effect(f, false);
    for (task::EffectId e = op.first_effect; e < op.first_effect + op.num_effects; ++e) {
      const task::ConditionalEffectView effect = task.effect(e);
      builder.add_conditional_effect(literals(effect.condition), facts(effect.add), facts(effect.del));
    }
  }
  for (task::AxiomId a : part.axioms) {
    const task::AxiomView axiom = task.axiom(a);
    builder.add_axiom(fact_map[axiom.head], literals(axiom.body), axiom.layer);
  }
  // Per variable and per goal literal of the part only: a task of many small parts stays linear.
  std::vector<task::FactId> initial;
  for (task::VariableId v : part.variables)
    for (task::FactId f : task.variable(v).facts)
      if (initially_true[f]) initial.push_back(fact_map[f]);
  builder.set_initial(std::move(initial));
  std::vector<task::Literal> goal;
  for (std::uint32_t k : part.goal_literals) goal.push_back({fact_map[task.goal()[k].fact], task.goal()[k].positive});
  builder.set_goal(std::move(goal));
  builder.set_action_costs(task.has_action_costs());
  builder.set_names(task.domain_name(), task.problem_name());
  return builder.finish();
}

}  // namespace

std::optional<SearchResult> solve_by_parts(const task::Task& task, const SearchOptions& options,
                                           const PartSolver& solve_part) {
  if (options.anytime || task.num_variables() < 2) return std::nullopt;
  const auto start = std::chrono::steady_clock::now();
  UnionFind sets(task.num_variables());
  auto var_of = [&](task::FactId f) { return task.fact(f).variable; };
  // Every variable an operator mentions joins the operator's group (the first it mentions).
  std::vector<std::int64_t> op_anchor(task.num_operators(), -1);
  for (task::OperatorId o = 0; o < task.num_operators(); ++o) {
    const task::OperatorView op = task.op(o);
    std::int64_t anchor = -1;
    auto join = [&](task::FactId f) {
      if (anchor < 0)
        anchor = var_of(f);
      else
        sets.unite(static_cast<std::uint32_t>(anchor), var_of(f));
    };
    for (const task::Literal& l : op.precondition) join(l.fact);
    for (task::FactId f : op.add) join(f);
    for (task::FactId f : op.del) join(f);
    for (task::EffectId e = op.first_effect; e < op.first_effect + op.num_explicit_effects; ++e) {
      const task::ConditionalEffectView effect = task.effect(e);
      for (const task::Literal& l : effect.condition) join(l.fact);
      for (task::FactId f : effect.add) join(f);
      for (task::FactId f : effect.del) join(f);
    }
    // A value map's expanded effects read and write its variable only: join it once, without expanding them.
    for (const task::ValueMapEffect& shift : op.value_maps) {
      const std::span<const std::uint32_t> to = task.value_map(shift.map);
      bool moves = false;
      for (std::uint32_t a = 0; a < to.size() && !moves; ++a) moves = to[a] != a;
      if (moves) join(task.variable(shift.variable).facts.front());
    }
    op_anchor[o] = anchor;
  }
  for (task::AxiomId a = 0; a < task.num_axioms(); ++a) {
    const task::AxiomView axiom = task.axiom(a);
    for (const task::Literal& l : axiom.body) sets.unite(var_of(axiom.head), var_of(l.fact));
  }
  // Parts, numbered by their smallest variable (deterministic).
  std::vector<std::int64_t> part_of_root(task.num_variables(), -1);
  std::vector<Part> parts;
  std::vector<std::uint32_t> part_of_var(task.num_variables());
  for (task::VariableId v = 0; v < task.num_variables(); ++v) {
    const std::uint32_t root = sets.find(v);
    if (part_of_root[root] < 0) {
      part_of_root[root] = static_cast<std::int64_t>(parts.size());
      parts.emplace_back();
    }
    part_of_var[v] = static_cast<std::uint32_t>(part_of_root[root]);
    parts[part_of_var[v]].variables.push_back(v);
  }
  if (parts.size() < 2) return std::nullopt;
  for (task::OperatorId o = 0; o < task.num_operators(); ++o)
    if (op_anchor[o] >= 0) parts[part_of_var[op_anchor[o]]].operators.push_back(o);
  for (task::AxiomId a = 0; a < task.num_axioms(); ++a)
    parts[part_of_var[var_of(task.axiom(a).head)]].axioms.push_back(a);
  for (std::uint32_t k = 0; k < task.goal().size(); ++k)
    parts[part_of_var[var_of(task.goal()[k].fact)]].goal_literals.push_back(k);

  SearchResult total;
  total.status = Status::solved;
  total.engine = options.engine;
  PartObserver observer(options.observer);
  std::size_t goal_parts = 0;
  for (const Part& p : parts) goal_parts += p.goal_literals.empty() ? 0 : 1;
  std::size_t index = 0;
  std::vector<task::FactId> fact_map(task.num_facts(), task::FactId(-1));
  std::vector<bool> initially_true(task.num_facts(), false);
  for (task::FactId f : task.initial_facts()) initially_true[f] = true;
  for (const Part& part : parts) {
    if (part.goal_literals.empty()) continue;
    ++index;
    const task::Task sub = build_part(task, part, initially_true, fact_map);
    for (task::VariableId v : part.variables)
      for (task::FactId f : task.variable(v).facts) fact_map[f] = task::FactId(-1);
    SearchOptions sub_options = options;
    sub_options.decompose = false;
    sub_options.observer = &observer;
    const double used = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    sub_options.limits.time_seconds = options.limits.time_seconds - used;
    if (!(sub_options.limits.time_seconds > 0)) {
      total.status = Status::time_limit;
      total.message = "time limit reached";
      break;
    }
    SearchResult r = solve_part(sub, sub_options);
    Statistics& s = total.statistics;
    s.expanded += r.statistics.expanded;
    s.generated += r.statistics.generated;
    s.evaluated += r.statistics.evaluated;
    s.pruned += r.statistics.pruned;
    s.peak_memory_bytes = std::max(s.peak_memory_bytes, r.statistics.peak_memory_bytes);
    if (r.status != Status::solved) {
      total.status = r.status;
      total.message =
          "independent part " + std::to_string(index) + " of " + std::to_string(goal_parts) + ": " + r.message;
      total.plan.clear();
      break;
    }
    for (task::OperatorId o : r.plan) total.plan.push_back(part.operators[o]);
    total.cost += r.cost;
    if (index == 1) total.engine = r.engine;
  }
  if (total.status == Status::solved && options.observer != nullptr) options.observer->on_plan(total.plan, total.cost);
  total.statistics.search_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  total.statistics.total_seconds = total.statistics.search_seconds;
  if (options.observer != nullptr)
    options.observer->on_message("solved as " + std::to_string(goal_parts) + " independent parts (of " +
                                 std::to_string(parts.size()) + ")");
  return total;
}

}  // namespace artiplan::search::detail
