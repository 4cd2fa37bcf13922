// Limits (time, memory) reported as explicit statuses, the embedding program's pruner, two planners at once,
// decomposition into independent parts, and the example program.

#include <gtest/gtest.h>

#include <cstdlib>

#include "articulated_problems.hpp"
#include "search_test_support.hpp"

namespace artiplan::search {
namespace {

/// 2^n reachable states, goal unreachable: a search that only a limit can stop.
task::Task huge_unsolvable_task(int n, bool isolated_goal = false) {
  task::TaskBuilder b;
  std::vector<task::FactId> bits;
  for (int i = 0; i < n; ++i) bits.push_back(b.add_fact("bit" + std::to_string(i)));
  const task::FactId never = b.add_fact("never");
  for (int i = 0; i < n; ++i) {
    b.begin_operator("toggle", {std::to_string(i)}, 1);
    if (i > 0) b.add_precondition({bits[i - 1], true});  // links the bits: no independent parts
    const task::Literal on[] = {{bits[i], true}}, off[] = {{bits[i], false}};
    const task::FactId bit[] = {bits[i]};
    b.add_conditional_effect(on, {}, bit);
    b.add_conditional_effect(off, bit, {});
  }
  // "never" needs bit0 both true and false: reachable in the delete relaxation (so heuristics see no dead end),
  // impossible in fact.
  // With isolated_goal, no operator mentions "never": the goal forms an independent part of its own.
  if (!isolated_goal) {
    b.begin_operator("finish", {}, 1);
    b.add_precondition({bits[0], true});
    b.add_precondition({bits[0], false});
    b.add_effect(never, true);
  }
  b.set_initial({bits[0]});
  b.set_goal({{never, true}});
  return b.finish();
}

TEST(Limits, TimeLimitGivesTimeLimitStatus) {
  const task::Task t = huge_unsolvable_task(40);
  for (const char* name : {"bfs", "astar", "gbfs", "bfws", "auto"}) {
    SearchOptions options;
    options.engine = name;
    options.limits.time_seconds = 0.2;
    options.decompose = false;  // else the goal's part alone shows at once that no plan exists
    const SearchResult r = solve(t, options);
    EXPECT_EQ(r.status, Status::time_limit) << name << ": " << r.message;
    EXPECT_TRUE(r.plan.empty());
  }
}

TEST(Limits, IndependentPartsShowUnsolvabilityAtOnce) {
  const task::Task t = huge_unsolvable_task(40, true);
  SearchOptions options;
  options.engine = "bfs";
  const SearchResult r = solve(t, options);
  EXPECT_EQ(r.status, Status::unsolvable);
  EXPECT_LT(r.statistics.expanded, 10U);
}

TEST(Limits, MemoryLimitGivesMemoryLimitStatus) {
  const task::Task t = huge_unsolvable_task(40);
  for (const char* name : {"bfs", "lazy-gbfs"}) {
    SearchOptions options;
    options.engine = name;
    options.limits.memory_mib = 8;
    options.decompose = false;
    const SearchResult r = solve(t, options);
    EXPECT_EQ(r.status, Status::memory_limit) << name << ": " << r.message;
    EXPECT_LT(r.statistics.peak_memory_bytes, 8U << 20);
    EXPECT_GT(r.statistics.peak_memory_bytes, 1U << 20);
  }
}

TEST(Pruner, EveryEngineCallsItAndItsPlansAvoidPrunedStates) {
  // Basic model, 3 joints: j1 0 -> 90 and j3 0 -> 270. Forbid "j1 at 90 while j3 still at 0", so j3 must move
  // first.
  const testing::LoadedTask loaded =
      testing::load_task(testing::source_path("domains/articulated/basic-domain.pddl"),
                         testing::source_path("domains/articulated/basic-3joints-90.pddl"));
  const task::Task& t = loaded.task;
  task::FactId j1_at_90 = 0, j3_at_0 = 0;
  for (task::FactId f = 0; f < t.num_facts(); ++f) {
    if (t.fact(f).name == "(angle-joint d90 j1)") j1_at_90 = f;
    if (t.fact(f).name == "(angle-joint d0 j3)") j3_at_0 = f;
  }
  ASSERT_NE(j1_at_90, j3_at_0);
  for (const EngineInfo& engine : engines()) {
    std::size_t calls = 0;
    SearchOptions options;
    options.engine = engine.name;
    options.pruner = [&](const StateView& s) {
      ++calls;
      return !(s.holds(j1_at_90) && s.holds(j3_at_0));
    };
    const SearchResult r = solve(t, options);
    ASSERT_EQ(r.status, Status::solved) << engine.name << ": " << r.message;
    EXPECT_GT(calls, 1U) << engine.name;
    EXPECT_GT(r.statistics.pruned, 0U) << engine.name;
    EXPECT_TRUE(testing::validate_plan(loaded, r.plan).valid) << engine.name;
    EXPECT_NE(t.operator_label(r.plan.front()).find("j3"), std::string::npos) << engine.name;
  }
}

TEST(Pruner, RejectedInitialStateMeansNoPlan) {
  const task::Task t = huge_unsolvable_task(3);
  SearchOptions options;
  options.engine = "bfs";
  options.pruner = [](const StateView&) { return false; };
  const SearchResult r = solve(t, options);
  EXPECT_EQ(r.status, Status::unsolvable);
  EXPECT_NE(r.message.find("pruner"), std::string::npos);
}

TEST(Decomposition, BasicModelSplitsIntoOptimalParts) {
  const std::string domain = testing::slurp_for_test(testing::source_path("domains/articulated/basic-domain.pddl"));
  const auto problem = testing::random_articulated_problem(false, 30, 30, 9);
  const testing::LoadedTask loaded = testing::load_task_strings(domain, problem.text);
  struct Messages : Observer {
    std::string all;
    void on_message(const std::string& text) override { all += text + "\n"; }
  } messages;
  SearchOptions options;
  options.engine = "astar";
  options.observer = &messages;
  const SearchResult r = solve(loaded.task, options);
  ASSERT_EQ(r.status, Status::solved);
  EXPECT_EQ(static_cast<int>(r.plan.size()), problem.optimal_length);
  EXPECT_TRUE(testing::validate_plan(loaded, r.plan).valid);
  EXPECT_NE(messages.all.find("30 independent parts"), std::string::npos) << messages.all;
}

}  // namespace
}  // namespace artiplan::search
