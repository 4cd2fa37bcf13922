// The optimal engine astar-scp and its heuristic (pattern databases, saturated cost partitioning): optimal
// lengths equal the closed form and breadth-first search on the conditional articulated model, plans pass the
// lifted validator, the heuristic never exceeds the true goal distance on random tasks with conditional
// effects (computed by brute force over the state space), and the engine refuses what it does not support.

#include <gtest/gtest.h>

#include <map>
#include <queue>
#include <random>

#include "articulated_problems.hpp"
#include "search/compiled_task.hpp"
#include "search/optimal/scp_heuristic.hpp"
#include "search/transition.hpp"
#include "search_test_support.hpp"

namespace artiplan::search {
namespace {

using task::FactId;
using task::Literal;
using task::Task;
using task::TaskBuilder;

constexpr std::int64_t unreachable = std::numeric_limits<std::int64_t>::max();

SearchResult solve_with(const Task& task, const std::string& engine) {
  SearchOptions options;
  options.engine = engine;
  options.limits.time_seconds = 30;
  return solve(task, options);
}

TEST(OptimalScp, ConditionalModelMatchesClosedFormAndBreadthFirst) {
  const std::string domain = testing::conditional_domain_text();
  int checked = 0;
  for (const auto& [joints, granularity] :
       std::vector<std::pair<std::size_t, int>>{{2, 90}, {3, 90}, {3, 60}, {4, 90}}) {
    for (unsigned seed = 1; seed <= 3; ++seed) {
      const auto problem = testing::random_articulated_problem(true, joints, granularity, seed);
      const testing::LoadedTask loaded = testing::load_task_strings(domain, problem.text);
      SCOPED_TRACE(std::to_string(joints) + " joints x " + std::to_string(granularity) + ", seed " +
                   std::to_string(seed));
      const SearchResult scp = solve_with(loaded.task, "astar-scp");
      ASSERT_EQ(scp.status, Status::solved) << scp.message;
      EXPECT_EQ(static_cast<int>(scp.plan.size()), problem.optimal_length);
      EXPECT_TRUE(testing::validate_plan(loaded, scp.plan).valid);
      const SearchResult bfs = solve_with(loaded.task, "bfs");
      ASSERT_EQ(bfs.status, Status::solved) << bfs.message;
      EXPECT_EQ(scp.plan.size(), bfs.plan.size());
      ++checked;
    }
  }
  EXPECT_EQ(checked, 12);
}

TEST(OptimalScp, ExactOnTheConditionalModelAndFewExpansions) {
  // The pairs of neighbouring joints, visited base first, see every joint's relative angle: the estimate at the
  // initial state is the optimum, and A* expands little more than the plan's states.
  const std::string domain = testing::conditional_domain_text();
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const auto problem = testing::random_articulated_problem(true, 8, 30, seed);
    const testing::LoadedTask loaded = testing::load_task_strings(domain, problem.text);
    optimal::ScpHeuristic heuristic(loaded.task, true);
    std::vector<FactId> init(loaded.task.initial_facts().begin(), loaded.task.initial_facts().end());
    EXPECT_EQ(heuristic.evaluate(init), problem.optimal_length) << "seed " << seed;
    const SearchResult result = solve_with(loaded.task, "astar-scp");
    ASSERT_EQ(result.status, Status::solved);
    EXPECT_EQ(static_cast<int>(result.plan.size()), problem.optimal_length);
    EXPECT_TRUE(testing::validate_plan(loaded, result.plan).valid);
    EXPECT_LE(result.statistics.expanded, static_cast<std::uint64_t>(problem.optimal_length) + 1);
  }
}

// ---- random tasks with conditional effects, against brute-force goal distances

/// Random multi-valued variables (some with a "none" value), operators with preconditions (equalities and
/// inequalities), unconditional effects and conditional effects whose conditions read any variable.
Task random_task(std::uint32_t seed, bool costs) {
  std::mt19937 rng(seed);
  auto below = [&rng](std::uint32_t n) { return std::uniform_int_distribution<std::uint32_t>(0, n - 1)(rng); };
  TaskBuilder b;
  std::vector<std::vector<FactId>> vars;
  for (std::uint32_t v = 0, n = 2 + below(3); v < n; ++v) {
    std::vector<FactId> facts;
    for (std::uint32_t k = 0, d = 2 + below(3); k < d; ++k)
      facts.push_back(b.add_fact("v" + std::to_string(v) + "=" + std::to_string(k)));
    b.add_variable("v" + std::to_string(v), facts, below(3) == 0);
    vars.push_back(facts);
  }
  auto any_fact = [&] {
    const auto& facts = vars[below(static_cast<std::uint32_t>(vars.size()))];
    return facts[below(static_cast<std::uint32_t>(facts.size()))];
  };
  auto literal = [&] { return Literal{any_fact(), below(4) != 0}; };
  for (std::uint32_t o = 0, n = 3 + below(6); o < n; ++o) {
    b.begin_operator("op" + std::to_string(o), {}, costs ? static_cast<std::int64_t>(below(4)) : 1);
    for (std::uint32_t i = 0, k = below(3); i < k; ++i) b.add_precondition(literal());
    if (below(2) == 0) b.add_effect(any_fact(), true);
    if (below(4) == 0) b.add_effect(any_fact(), false);
    for (std::uint32_t e = 0, k = below(4); e < k; ++e) {
      std::vector<Literal> condition;
      for (std::uint32_t i = 0, c = below(3); i < c; ++i) condition.push_back(literal());
      std::vector<FactId> add, del;
      (below(3) == 0 ? del : add).push_back(any_fact());
      b.add_conditional_effect(condition, add, del);
    }
  }
  std::vector<FactId> init;
  for (const auto& facts : vars) init.push_back(facts[below(static_cast<std::uint32_t>(facts.size()))]);
  b.set_initial(init);
  std::vector<Literal> goal;
  for (std::uint32_t i = 0, k = 1 + below(3); i < k; ++i) goal.push_back(literal());
  b.set_goal(goal);
  b.set_action_costs(costs);
  return b.finish();
}

/// Every reachable state (as one value per variable) with its optimal cost to the goal, under the search's own
/// successor semantics.
std::map<std::vector<std::uint32_t>, std::int64_t> goal_distances(const detail::CompiledTask& compiled, bool unit) {
  detail::Transition transition(compiled);
  const std::size_t n = compiled.domain_size.size();
  const std::uint32_t words = compiled.layout.words();
  auto values_of = [&](const detail::Word* s) {
    std::vector<std::uint32_t> v(n);
    for (std::uint32_t i = 0; i < n; ++i) v[i] = compiled.layout.get(s, static_cast<std::uint32_t>(i));
    return v;
  };
  std::vector<std::vector<detail::Word>> states{std::vector<detail::Word>(words)};
  transition.initial_state(states[0].data());
  std::map<std::vector<std::uint32_t>, std::size_t> id{{values_of(states[0].data()), 0}};
  std::vector<std::vector<std::pair<std::size_t, std::int64_t>>> predecessors(1);
  std::vector<detail::Word> next(words);
  for (std::size_t i = 0; i < states.size(); ++i) {
    for (std::uint32_t o = 0; o < compiled.operators.size(); ++o) {
      const detail::CompiledOperator& op = compiled.operators[o];
      if (!op.satisfiable || !compiled.satisfied(states[i].data(), op.precondition)) continue;
      transition.apply(states[i].data(), o, next.data());
      auto [it, inserted] = id.emplace(values_of(next.data()), states.size());
      if (inserted) {
        states.push_back(next);
        predecessors.emplace_back();
      }
      predecessors[it->second].emplace_back(i, unit ? 1 : op.cost);
    }
  }
  std::vector<std::int64_t> cost(states.size(), unreachable);
  using Entry = std::pair<std::int64_t, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  for (std::size_t i = 0; i < states.size(); ++i)
    if (compiled.is_goal(states[i].data())) {
      cost[i] = 0;
      open.emplace(0, i);
    }
  while (!open.empty()) {
    const auto [c, s] = open.top();
    open.pop();
    if (c > cost[s]) continue;
    for (const auto& [p, step] : predecessors[s])
      if (c + step < cost[p]) {
        cost[p] = c + step;
        open.emplace(cost[p], p);
      }
  }
  std::map<std::vector<std::uint32_t>, std::int64_t> result;
  for (const auto& [values, i] : id) result[values] = cost[i];
  return result;
}

TEST(OptimalScp, AdmissibleOnRandomConditionalTasks) {
  int informative = 0, states = 0;
  for (std::uint32_t seed = 1; seed <= 300; ++seed) {
    for (const bool costs : {false, true}) {
      const Task task = random_task(seed, costs);
      const detail::CompiledTask compiled(task);
      optimal::ScpHeuristic heuristic(compiled, !costs);
      ASSERT_TRUE(heuristic.build());
      for (const auto& [values, distance] : goal_distances(compiled, !costs)) {
        SCOPED_TRACE("seed " + std::to_string(seed) + (costs ? " with costs" : " unit"));
        const std::int64_t h = heuristic.evaluate_values(values);
        ++states;
        if (h == Heuristic::dead_end) {
          EXPECT_EQ(distance, unreachable);  // a dead end in an abstraction is one in the task
          continue;
        }
        if (distance != unreachable) {
          EXPECT_LE(h, distance);
          if (h > 0 && h == distance) ++informative;
        }
      }
    }
  }
  EXPECT_GT(states, 2000);
  EXPECT_GT(informative, 200);  // the generator must make the heuristic work for the check to mean much
}

/// The plan replayed step by step (each precondition checked) ends in a goal state.
bool replay_reaches_goal(const detail::CompiledTask& compiled, const std::vector<std::uint32_t>& plan) {
  detail::Transition transition(compiled);
  std::vector<detail::Word> state(compiled.layout.words()), next(compiled.layout.words());
  transition.initial_state(state.data());
  for (std::uint32_t o : plan) {
    if (!compiled.satisfied(state.data(), compiled.operators[o].precondition)) return false;
    transition.apply(state.data(), o, next.data());
    state.swap(next);
  }
  return compiled.is_goal(state.data());
}

TEST(OptimalScp, AdmissibleOnAHandMadeConditionalTask) {
  // A dial d0 -> d1 -> d2 -> d0 turned by one operator (one conditional effect per position, as in the articulated
  // model), which also lights the lamp when the switch is on (a condition outside any pattern with the lamp and the
  // dial); the switch can be pressed only at d2, and the goal is the lamp lit with the dial back at d0.
  TaskBuilder b;
  const FactId d0 = b.add_fact("d0"), d1 = b.add_fact("d1"), d2 = b.add_fact("d2");
  const FactId on = b.add_fact("on"), dark = b.add_fact("dark"), lit = b.add_fact("lit");
  b.add_variable("dial", {d0, d1, d2}, false);
  b.add_variable("lamp", {dark, lit}, false);
  b.begin_operator("turn", {}, 1);
  const FactId dial[] = {d0, d1, d2};
  for (int i = 0; i < 3; ++i) {
    const std::vector<Literal> condition{{dial[i], true}};
    const std::vector<FactId> add{dial[(i + 1) % 3]}, del{dial[i]};
    b.add_conditional_effect(condition, add, del);
  }
  const std::vector<Literal> switched{{on, true}};
  const std::vector<FactId> light{lit}, unlight{dark};
  b.add_conditional_effect(switched, light, unlight);
  b.begin_operator("press", {}, 1);
  b.add_precondition({d2, true});
  b.add_effect(on, true);
  b.begin_operator("release", {}, 1);
  b.add_precondition({on, true});
  b.add_effect(on, false);
  b.set_initial({d0, dark});
  b.set_goal({{lit, true}, {d0, true}});
  const Task task = b.finish();
  const detail::CompiledTask compiled(task);
  optimal::ScpHeuristic heuristic(compiled, true);
  ASSERT_TRUE(heuristic.build());
  const auto distances = goal_distances(compiled, true);
  // Every dial x switch x lamp combination but the dark lamp with the switch on at d0 or d1 (the switch goes on at
  // d2 only, and the next turn lights the lamp).
  EXPECT_EQ(distances.size(), 10U);
  int exact = 0;
  for (const auto& [values, distance] : distances) {
    ASSERT_NE(distance, unreachable);
    const std::int64_t h = heuristic.evaluate_values(values);
    EXPECT_LE(h, distance);
    exact += h == distance ? 1 : 0;
  }
  EXPECT_GT(exact, 1);
  // From the start: turn twice to d2, press, turn to d0 (lighting the lamp): 4 steps, as breadth-first search.
  const SearchResult scp = solve_with(task, "astar-scp"), bfs = solve_with(task, "bfs");
  ASSERT_EQ(scp.status, Status::solved);
  ASSERT_EQ(bfs.status, Status::solved);
  EXPECT_EQ(scp.plan.size(), 4U);
  EXPECT_EQ(bfs.plan.size(), 4U);
  EXPECT_TRUE(replay_reaches_goal(compiled, scp.plan));
}

TEST(OptimalScp, OptimalCostOnRandomTasksAgainstUniformCostSearch) {
  int solved = 0;
  for (std::uint32_t seed = 1; seed <= 150; ++seed) {
    const Task task = random_task(seed, true);
    const detail::CompiledTask compiled(task);
    const auto distances = goal_distances(compiled, false);
    std::vector<detail::Word> packed(compiled.layout.words());
    detail::Transition(compiled).initial_state(packed.data());
    std::vector<std::uint32_t> init(compiled.domain_size.size());
    for (std::uint32_t v = 0; v < init.size(); ++v) init[v] = compiled.layout.get(packed.data(), v);
    const std::int64_t optimum = distances.at(init);
    SearchOptions options;
    options.engine = "astar-scp";
    options.decompose = false;
    const SearchResult result = solve(task, options);
    options.engine = "astar";
    options.engine_options = {{"heuristic", "blind"}};
    const SearchResult reference = solve(task, options);
    SCOPED_TRACE("seed " + std::to_string(seed));
    ASSERT_EQ(result.status, reference.status) << result.message;
    ASSERT_EQ(result.status == Status::solved, optimum != unreachable);
    if (result.status != Status::solved) continue;
    EXPECT_EQ(result.cost, reference.cost);
    EXPECT_EQ(result.cost, optimum);
    EXPECT_TRUE(replay_reaches_goal(compiled, result.plan));
    ++solved;
  }
  EXPECT_GT(solved, 50);
}

TEST(OptimalScp, DeclaresItsSupport) {
  const std::vector<EngineInfo> all = engines();
  const auto it = std::find_if(all.begin(), all.end(), [](const EngineInfo& e) { return e.name == "astar-scp"; });
  ASSERT_NE(it, all.end());
  EXPECT_TRUE(it->optimal);
  EXPECT_TRUE(it->conditional_effects);
  EXPECT_TRUE(it->action_costs);
  EXPECT_TRUE(it->axioms);
}

TEST(OptimalScp, DerivedVariablesStayOutOfThePatterns) {
  // goal: the derived d, which holds when p and q do; p costs 1, q costs 2 or comes with p for 4.
  TaskBuilder b;
  const FactId p = b.add_fact("p"), q = b.add_fact("q"), d = b.add_fact("d", true);
  b.begin_operator("make-p", {}, 1);
  b.add_effect(p, true);
  b.begin_operator("make-q", {}, 2);
  b.add_effect(q, true);
  b.begin_operator("make-both", {}, 4);
  b.add_effect(p, true);
  b.add_effect(q, true);
  const std::vector<Literal> body{{p, true}, {q, true}};
  b.add_axiom(d, body, 0);
  b.set_initial({});
  b.set_goal({{d, true}});
  b.set_action_costs(true);
  const Task task = b.finish();
  const SearchResult result = solve_with(task, "astar-scp");
  ASSERT_EQ(result.status, Status::solved) << result.message;
  EXPECT_EQ(result.cost, 3);
  EXPECT_EQ(result.plan.size(), 2U);
}

TEST(OptimalScp, ReportsTheTimeLimitWhileBuilding) {
  const auto problem = testing::random_articulated_problem(true, 6, 30, 1);
  const testing::LoadedTask loaded = testing::load_task_strings(testing::conditional_domain_text(), problem.text);
  SearchOptions options;
  options.engine = "astar-scp";
  options.limits.time_seconds = 1e-9;
  const SearchResult result = solve(loaded.task, options);
  EXPECT_EQ(result.status, Status::time_limit);
  EXPECT_TRUE(result.plan.empty());
}

}  // namespace
}  // namespace artiplan::search
