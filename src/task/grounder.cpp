// ground(): normalise, instantiate by relaxed reachability, find mutex groups, build the Task.

#include "artiplan/task/grounder.hpp"

#include <algorithm>
#include <chrono>
#include <unordered_map>

#include "task/ground_task.hpp"
#include "task/mutex.hpp"
#include "task/normalize.hpp"

namespace artiplan::task {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string atom_name(const detail::LiftedTask& lifted, const detail::AtomTable& table, std::uint32_t atom) {
  std::string name = "(" + lifted.predicates[table.predicate(atom)].name;
  for (std::uint32_t object : table.arg_span(atom)) {
    name += ' ';
    name += lifted.objects[object];
  }
  return name + ")";
}

/// The value maps of the grounded task's fact maps: a fact map whose facts all lie in one variable is one
/// table on it; any other (or a second map on one variable in an operator) stays conditional effects.
struct ValueMaps {
  struct List {
    std::vector<ValueMapEffect> entries;              // sorted by variable
    std::vector<std::pair<FactId, FactId>> expanded;  // pairs left as conditional effects
  };
  std::unordered_map<std::uint32_t, List> lists;  // by the first index of the operator's range of map_lists
};

ValueMaps value_maps(const detail::GroundTask& g, const std::vector<detail::MutexGroup>& groups, TaskBuilder& b) {
  constexpr std::uint32_t none = UINT32_MAX;
  std::vector<std::uint32_t> group_of(g.fact_atom.size(), none), value_of(g.fact_atom.size(), 0);
  for (std::uint32_t v = 0; v < groups.size(); ++v)
    for (std::uint32_t i = 0; i < groups[v].facts.size(); ++i) {
      group_of[groups[v].facts[i]] = v;
      value_of[groups[v].facts[i]] = i;
    }
  std::vector<ValueMapEffect> of_map(g.fact_maps.size(), ValueMapEffect{none, none});
  std::vector<std::uint32_t> table;
  for (std::uint32_t m = 0; m < g.fact_maps.size(); ++m) {
    const detail::GroundTask::FactMap& map = g.fact_maps[m];
    const std::uint32_t v = group_of[g.map_pairs[map.pairs_begin].first];
    if (v == none) continue;
    const detail::MutexGroup& group = groups[v];
    table.resize(group.facts.size() + (group.has_none_value ? 1 : 0));
    for (std::uint32_t a = 0; a < table.size(); ++a) table[a] = a;
    bool one_variable = true;
    for (std::uint32_t k = map.pairs_begin; k < map.pairs_end && one_variable; ++k) {
      const auto [from, to] = g.map_pairs[k];
      one_variable = group_of[from] == v && group_of[to] == v;
      table[value_of[from]] = value_of[to];
    }
    if (one_variable) of_map[m] = ValueMapEffect{v, b.add_value_map(table)};
  }
  ValueMaps out;
  for (const detail::GroundTask::Operator& op : g.operators) {
    if (op.maps_begin == op.maps_end) continue;
    auto [it, fresh] = out.lists.try_emplace(op.maps_begin);
    if (!fresh) continue;
    std::vector<std::pair<ValueMapEffect, std::uint32_t>> entries;  // (entry, fact map)
    auto expand = [&](std::uint32_t m) {
      for (std::uint32_t k = g.fact_maps[m].pairs_begin; k < g.fact_maps[m].pairs_end; ++k)
        it->second.expanded.push_back(g.map_pairs[k]);
    };
    for (std::uint32_t k = op.maps_begin; k < op.maps_end; ++k) {
      const std::uint32_t m = g.map_lists[k];
      if (of_map[m].variable == none)
        expand(m);
      else
        entries.emplace_back(of_map[m], m);
    }
    std::sort(entries.begin(), entries.end(),
              [](const auto& x, const auto& y) { return x.first.variable < y.first.variable; });
    for (std::size_t k = 0; k < entries.size(); ++k) {
      const bool shared = (k > 0 && entries[k - 1].first.variable == entries[k].first.variable) ||
                          (k + 1 < entries.size() && entries[k + 1].first.variable == entries[k].first.variable);
      if (shared)
        expand(entries[k].second);
      else
        it->second.entries.push_back(entries[k].first);
    }
  }
  return out;
}

Task build_task(const detail::LiftedTask& lifted, const detail::AtomTable& table, const detail::GroundTask& g,
                const std::vector<detail::MutexGroup>& groups) {
  TaskBuilder b;
  std::size_t fact_arguments = 0;
  for (const std::uint32_t atom : g.fact_atom) fact_arguments += table.arg_span(atom).size();
  std::size_t operator_arguments = 0;
  for (const detail::GroundTask::Operator& op : g.operators)
    operator_arguments += lifted.actions[op.action].num_parameters;
  b.reserve(g.fact_atom.size(), g.operators.size(), fact_arguments + operator_arguments, g.literals.size(),
            g.lists.size());
  std::vector<std::string> arguments;
  for (std::size_t f = 0; f < g.fact_atom.size(); ++f) {
    const std::uint32_t atom = g.fact_atom[f];
    arguments.clear();
    for (std::uint32_t object : table.arg_span(atom)) arguments.push_back(lifted.objects[object]);
    b.add_fact(atom_name(lifted, table, atom), lifted.predicates[table.predicate(atom)].name, arguments,
               g.fact_derived[f]);
  }
  for (const detail::MutexGroup& group : groups) b.add_variable(group.name, group.facts, group.has_none_value);
  const ValueMaps maps = value_maps(g, groups, b);

  for (const detail::GroundTask::Operator& op : g.operators) {
    const detail::LiftedAction& action = lifted.actions[op.action];
    arguments.clear();
    const std::uint32_t* binding = table.args(op.atom);
    for (std::uint32_t i = 0; i < action.num_parameters; ++i) arguments.push_back(lifted.objects[binding[i]]);
    b.begin_operator(action.name, std::move(arguments), op.cost);
    for (std::uint32_t k = op.pre_begin; k < op.pre_end; ++k) b.add_precondition(g.literals[k]);
    for (std::uint32_t k = op.add_begin; k < op.add_end; ++k) b.add_effect(g.lists[k], true);
    for (std::uint32_t k = op.del_begin; k < op.del_end; ++k) b.add_effect(g.lists[k], false);
    for (std::uint32_t e = op.effects_begin; e < op.effects_end; ++e) {
      const detail::GroundTask::Effect& eff = g.effects[e];
      const std::span<const Literal> literals(g.literals);
      const std::span<const FactId> lists(g.lists);
      b.add_conditional_effect(literals.subspan(eff.cond_begin, eff.cond_end - eff.cond_begin),
                               lists.subspan(eff.add_begin, eff.add_end - eff.add_begin),
                               lists.subspan(eff.del_begin, eff.del_end - eff.del_begin));
    }
    if (op.maps_begin == op.maps_end) continue;
    const ValueMaps::List& list = maps.lists.at(op.maps_begin);
    for (const auto& [from, to] : list.expanded) {
      const Literal condition{from, true};
      b.add_conditional_effect({&condition, 1}, {&to, 1}, {&from, 1});
    }
    b.set_value_maps(list.entries);
  }
  for (const detail::GroundTask::Axiom& a : g.axioms) {
    const std::span<const Literal> literals(g.literals);
    b.add_axiom(a.head, literals.subspan(a.body_begin, a.body_end - a.body_begin), a.layer);
  }
  b.set_initial(g.initial);
  std::vector<Literal> goal = g.goal;
  if (g.goal_impossible) {
    // A fact that nothing ever adds: the goal is unreachable, and the task says so plainly.
    goal.assign(1, Literal{b.add_fact("(unreachable-goal)"), true});
  }
  b.set_goal(std::move(goal));
  b.set_action_costs(lifted.use_costs);
  b.set_names(lifted.domain_name, lifted.problem_name);
  return b.finish();
}

}  // namespace

Task ground(const pddl::Domain& domain, const pddl::Problem& problem, const GroundingOptions& options,
            GroundingStatistics* statistics) {
  const auto start = Clock::now();
  detail::NormalizeOptions normalize_options;
  normalize_options.max_disjunction_copies = options.max_disjunction_copies;
  const detail::LiftedTask lifted = detail::normalize(domain, problem, normalize_options);
  const double normalize_seconds = seconds_since(start);
  auto check_stop = [&options] {
    if (options.stop && options.stop()) throw TimeLimitError();
  };
  check_stop();

  const auto ground_start = Clock::now();
  detail::AtomTable table;
  detail::InstantiateOptions instantiate_options;
  instantiate_options.merge_duplicate_operators = options.merge_duplicate_operators;
  instantiate_options.value_maps = options.value_maps;
  instantiate_options.stop = options.stop;
  const detail::GroundTask g = detail::instantiate(lifted, table, instantiate_options);
  const double ground_seconds = seconds_since(ground_start);
  check_stop();

  const auto mutex_start = Clock::now();
  std::vector<detail::MutexGroup> groups;
  detail::MutexStatistics mutex_statistics;
  if (options.find_mutex_groups) groups = detail::find_mutex_groups(lifted, table, g, &mutex_statistics);
  const double mutex_seconds = seconds_since(mutex_start);
  check_stop();

  Task task = build_task(lifted, table, g, groups);
  if (statistics != nullptr) {
    statistics->normalize_seconds = normalize_seconds;
    statistics->ground_seconds = ground_seconds;
    statistics->mutex_seconds = mutex_seconds;
    statistics->total_seconds = seconds_since(start);
    statistics->relaxed_reachable_facts = g.relaxed_reachable_facts;
    statistics->static_facts = g.static_facts;
    statistics->pruned_operators = g.pruned_operators;
    statistics->mutex_groups = groups.size();
    statistics->duplicate_operators = g.duplicate_operators;
    statistics->compiled_disjunctions = lifted.compiled_disjunctions;
    statistics->invariant_candidates = mutex_statistics.candidates;
  }
  return task;
}

}  // namespace artiplan::task
