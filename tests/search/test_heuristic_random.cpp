// Admissibility and consistency of the heuristics on random small tasks (multi-valued variables, binary facts,
// negative and conditional conditions, axioms, costs), against optimal costs from a brute-force uniform-cost
// search that implements the PDDL semantics independently of the heuristics.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <queue>
#include <random>
#include <vector>

#include "artiplan/search/heuristic.hpp"
#include "artiplan/task/task.hpp"

namespace {

using artiplan::search::Heuristic;
using artiplan::search::make_heuristic;
using artiplan::task::FactId;
using artiplan::task::Literal;
using artiplan::task::Task;
using artiplan::task::TaskBuilder;

using State = std::uint32_t;  // a bit per fact; the random tasks have at most 32 facts
constexpr std::int64_t infinite = Heuristic::dead_end;

bool holds(State s, const Literal& l) {
  return (((s >> l.fact) & 1U) != 0) == l.positive;
}
bool holds_all(State s, std::span<const Literal> literals) {
  return std::all_of(literals.begin(), literals.end(), [s](const Literal& l) { return holds(s, l); });
}

// Stratified axiom evaluation: derived facts start false, each layer runs to a fixpoint.
State with_axioms(const Task& task, State s) {
  for (FactId f = 0; f < task.num_facts(); ++f)
    if (task.fact(f).derived) s &= ~(1U << f);
  for (std::uint32_t layer = 0; layer < task.num_axiom_layers(); ++layer) {
    for (bool changed = true; changed;) {
      changed = false;
      for (std::uint32_t a = 0; a < task.num_axioms(); ++a) {
        const auto axiom = task.axiom(a);
        if (axiom.layer != layer || ((s >> axiom.head) & 1U) || !holds_all(s, axiom.body)) continue;
        s |= 1U << axiom.head;
        changed = true;
      }
    }
  }
  return s;
}

// Effect conditions read the state before the operator; deletes apply before adds.
State apply(const Task& task, State s, artiplan::task::OperatorId o) {
  const auto view = task.op(o);
  State del = 0, add = 0;
  for (FactId f : view.del) del |= 1U << f;
  for (FactId f : view.add) add |= 1U << f;
  for (std::uint32_t i = 0; i < view.num_effects; ++i) {
    const auto effect = task.effect(view.first_effect + i);
    if (!holds_all(s, effect.condition)) continue;
    for (FactId f : effect.del) del |= 1U << f;
    for (FactId f : effect.add) add |= 1U << f;
  }
  return with_axioms(task, (s & ~del) | add);
}

// All states reachable from the initial state, and for each its optimal cost to the goal.
std::map<State, std::int64_t> optimal_costs(const Task& task, bool unit_costs) {
  State init = 0;
  for (FactId f : task.initial_facts()) init |= 1U << f;
  init = with_axioms(task, init);
  std::vector<State> states{init};
  std::map<State, std::vector<std::pair<State, std::int64_t>>> predecessors;
  for (std::size_t i = 0; i < states.size(); ++i) {
    const State s = states[i];
    for (artiplan::task::OperatorId o = 0; o < task.num_operators(); ++o) {
      if (!holds_all(s, task.op(o).precondition)) continue;
      const State t = apply(task, s, o);
      const std::int64_t cost = unit_costs ? 1 : task.op(o).cost;
      if (!predecessors.count(t) && t != init) states.push_back(t);
      predecessors[t].emplace_back(s, cost);
    }
  }
  // Backward uniform-cost search from every goal state.
  std::map<State, std::int64_t> cost;
  using Entry = std::pair<std::int64_t, State>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  for (State s : states) {
    cost[s] = infinite;
    if (holds_all(s, task.goal())) {
      cost[s] = 0;
      open.emplace(0, s);
    }
  }
  while (!open.empty()) {
    const auto [c, s] = open.top();
    open.pop();
    if (c > cost[s]) continue;
    for (const auto& [p, step] : predecessors[s]) {
      if (c + step < cost[p]) {
        cost[p] = c + step;
        open.emplace(cost[p], p);
      }
    }
  }
  return cost;
}

// Random tasks whose variables keep their mutex property: an effect on a multi-valued variable sets one value
// and deletes the others, and no two effects of one operator touch the same variable.
Task random_task(std::uint32_t seed) {
  std::mt19937 rng(seed);
  auto below = [&rng](std::uint32_t n) { return std::uniform_int_distribution<std::uint32_t>(0, n - 1)(rng); };
  TaskBuilder b;
  std::vector<std::vector<FactId>> variables;  // non-derived: multi-valued ones first, then binary ones
  const std::uint32_t multi = 1 + below(3), binary = 1 + below(2);
  for (std::uint32_t v = 0; v < multi; ++v) {
    std::vector<FactId> facts;
    for (std::uint32_t k = 0, d = 2 + below(2); k < d; ++k)
      facts.push_back(b.add_fact("v" + std::to_string(v) + "=" + std::to_string(k)));
    b.add_variable("v" + std::to_string(v), facts, /*has_none_value=*/false);
    variables.push_back(facts);
  }
  for (std::uint32_t v = 0; v < binary; ++v) variables.push_back({b.add_fact("b" + std::to_string(v))});
  std::vector<FactId> base;
  for (const auto& facts : variables) base.insert(base.end(), facts.begin(), facts.end());
  const bool with_axioms = below(2) == 0;
  std::vector<FactId> derived;
  if (with_axioms) {
    derived.push_back(b.add_fact("d0", true));
    derived.push_back(b.add_fact("d1", true));
  }
  auto random_literal = [&](bool allow_derived) {
    if (allow_derived && !derived.empty() && below(4) == 0) return Literal{derived[below(2)], below(3) != 0};
    return Literal{base[below(static_cast<std::uint32_t>(base.size()))], below(3) != 0};
  };
  // Sets variable v: a value of a multi-valued one, or adds/deletes a binary fact.
  auto random_assignment = [&](std::uint32_t v, std::vector<FactId>& add, std::vector<FactId>& del) {
    const auto& facts = variables[v];
    if (facts.size() == 1) {
      (below(2) == 0 ? add : del).push_back(facts[0]);
      return;
    }
    const std::uint32_t value = below(static_cast<std::uint32_t>(facts.size()));
    for (std::uint32_t k = 0; k < facts.size(); ++k) (k == value ? add : del).push_back(facts[k]);
  };
  const auto num_variables = static_cast<std::uint32_t>(variables.size());
  for (std::uint32_t o = 0, n = 3 + below(5); o < n; ++o) {
    b.begin_operator("op" + std::to_string(o), {}, static_cast<std::int64_t>(below(4)));
    for (std::uint32_t i = 0, k = below(3); i < k; ++i) b.add_precondition(random_literal(true));
    std::vector<std::uint32_t> order(num_variables);
    for (std::uint32_t v = 0; v < num_variables; ++v) order[v] = v;
    std::shuffle(order.begin(), order.end(), rng);
    std::size_t next = 0;
    std::vector<FactId> add, del;
    if (below(3) != 0) random_assignment(order[next++], add, del);
    for (FactId f : add) b.add_effect(f, true);
    for (FactId f : del) b.add_effect(f, false);
    for (std::uint32_t e = 0, k = below(3); e < k && next < order.size(); ++e) {
      std::vector<Literal> condition;
      for (std::uint32_t i = 0, c = 1 + below(2); i < c; ++i) condition.push_back(random_literal(true));
      add.clear();
      del.clear();
      random_assignment(order[next++], add, del);
      b.add_conditional_effect(condition, add, del);
    }
  }
  if (with_axioms) {
    for (std::uint32_t i = 0; i < 2; ++i) {
      std::vector<Literal> body{random_literal(false), random_literal(false)};
      b.add_axiom(derived[0], body, 0);
    }
    std::vector<Literal> body{Literal{derived[0], below(2) == 0}, random_literal(false)};
    b.add_axiom(derived[1], body, 1);
  }
  std::vector<FactId> init;
  for (const auto& facts : variables) {
    if (facts.size() > 1)
      init.push_back(facts[below(static_cast<std::uint32_t>(facts.size()))]);
    else if (below(2) == 0)
      init.push_back(facts[0]);
  }
  b.set_initial(init);
  std::vector<Literal> goal;
  for (std::uint32_t i = 0, k = 1 + below(2); i < k; ++i) goal.push_back(random_literal(true));
  b.set_goal(goal);
  b.set_action_costs(true);
  return b.finish();
}

std::vector<FactId> facts_of(State s) {
  std::vector<FactId> facts;
  for (FactId f = 0; f < 32; ++f)
    if ((s >> f) & 1U) facts.push_back(f);
  return facts;
}

void check_task(std::uint32_t seed, bool unit_costs, int& solvable_states) {
  const Task task = random_task(seed);
  const auto optimal = optimal_costs(task, unit_costs);
  std::map<std::string, std::unique_ptr<Heuristic>> h;
  for (const std::string& name : artiplan::search::heuristic_names()) h[name] = make_heuristic(name, task, unit_costs);
  for (const auto& [state, cost] : optimal) {
    const std::vector<FactId> facts = facts_of(state);
    std::map<std::string, std::int64_t> value;
    for (auto& [name, heuristic] : h) value[name] = heuristic->evaluate(facts);
    SCOPED_TRACE("seed " + std::to_string(seed) + (unit_costs ? " unit" : "") + " state " + std::to_string(state));
    if (cost != infinite) ++solvable_states;
    for (const char* admissible : {"max", "lmcut", "blind", "scp"}) {
      if (cost != infinite) {
        EXPECT_LE(value[admissible], cost) << admissible;
      }
    }
    const bool goal = holds_all(state, task.goal());
    EXPECT_EQ(value["goalcount"] == 0, goal);
    if (goal) {
      EXPECT_EQ(value["blind"], 0);
    }
    // All relaxation heuristics agree on dead ends, and a relaxed dead end is a real one.
    const bool dead = value["max"] == infinite;
    for (const char* name : {"add", "ff", "lmcut"}) EXPECT_EQ(value[name] == infinite, dead) << name;
    if (dead) {
      EXPECT_EQ(cost, infinite);
      continue;
    }
    // hFF is the cost of a valid (layered) relaxed plan, so it bounds h+ and thus hmax and LM-cut from above.
    EXPECT_LE(value["lmcut"], value["ff"]);
    EXPECT_LE(value["max"], value["ff"]);
    EXPECT_LE(value["max"], value["lmcut"]);
    EXPECT_LE(value["max"], value["add"]);
    EXPECT_EQ(value["ff"] == 0, value["max"] == 0);
  }
}

TEST(HeuristicRandom, AdmissibleAndConsistentWithBruteForce) {
  int solvable_states = 0;
  for (std::uint32_t seed = 1; seed <= 400; ++seed) {
    check_task(seed, /*unit_costs=*/false, solvable_states);
    check_task(seed, /*unit_costs=*/true, solvable_states);
  }
  EXPECT_GT(solvable_states, 1000);  // the generator must produce non-trivial tasks for the checks to mean much
}

}  // namespace
