// The interleaved portfolio: stages take turns, so a stage that would run forever does not delay one that
// solves the task quickly; the outcome says what every started stage did. Checked through turns and effort, not
// wall time.

#include <gtest/gtest.h>

#include "articulated_problems.hpp"
#include "search/compiled_task.hpp"
#include "search/interleaving.hpp"
#include "search/successor_generator.hpp"
#include "search_test_support.hpp"

namespace artiplan::search {
namespace {

// A stage that never finishes on its own: it only checks its limits (as an engine does at every expansion).
detail::Outcome endless(const detail::EngineInput& in, std::uint64_t& checks) {
  detail::Outcome outcome;
  while (true) {
    ++checks;
    if (auto limit = in.guard.check([] { return std::size_t{0}; })) {
      outcome.status = *limit;
      return outcome;
    }
  }
}

// A stage that needs `work` checks, then reports a plan.
detail::Outcome quick(const detail::EngineInput& in, std::uint64_t work) {
  detail::Outcome outcome;
  for (std::uint64_t i = 0; i < work; ++i)
    if (auto limit = in.guard.check([] { return std::size_t{0}; })) {
      outcome.status = *limit;
      return outcome;
    }
  outcome.status = Status::solved;
  return outcome;
}

struct Fixture {
  task::Task task = testing::load_task(testing::source_path("domains/classic/gripper/domain.pddl"),
                                       testing::source_path("domains/classic/gripper/p01.pddl"))
                        .task;
  detail::CompiledTask compiled{task};
  detail::SuccessorGenerator generator{compiled};
  detail::SearchContext context{compiled, generator};
  SearchOptions options;
  detail::EngineSettings settings;
  Statistics statistics;
};

TEST(Interleaving, AStageThatWouldRunForeverDoesNotDelayTheNext) {
  Fixture f;
  f.options.limits.time_seconds = 1000;  // stage 1 alone would take all of it
  detail::LimitGuard guard(f.options.limits, nullptr, f.statistics);
  const detail::EngineInput in{f.compiled, f.generator, f.options, guard, f.context, f.settings};
  std::uint64_t endless_checks = 0;
  const std::vector<detail::Stage> stages{
      {"endless", [&](const detail::EngineInput& s) { return endless(s, endless_checks); }, 0.02},
      {"quick", [](const detail::EngineInput& s) { return quick(s, 1000); }, 0.02}};
  const detail::Outcome outcome = detail::run_interleaved(in, stages);
  EXPECT_EQ(outcome.status, Status::solved);
  EXPECT_EQ(outcome.engine, "quick");
  ASSERT_EQ(outcome.stages.size(), 2U);
  // The endless stage was paused after each slice and stopped when the second stage solved the task. The quick
  // stage usually needs one turn; on a loaded machine its thread may miss its first slice, so count relative turns.
  EXPECT_EQ(outcome.stages[0].engine, "endless");
  EXPECT_EQ(outcome.stages[0].status, Status::time_limit);
  EXPECT_GT(endless_checks, 0U);
  EXPECT_GE(outcome.stages[1].turns, 1U);
  EXPECT_LE(outcome.stages[1].turns, 4U);  // far from the 1000 s the endless stage alone would take
  EXPECT_EQ(outcome.stages[0].turns, outcome.stages[1].turns + 1);  // each of its slices, then the stop turn
  EXPECT_EQ(outcome.stages[1].status, Status::solved);
}

TEST(Interleaving, SlowStageKeepsItsStateAcrossTurns) {
  // Work that takes several slices: the stage resumes where it paused (its count goes on), and wins.
  Fixture f;
  f.options.limits.time_seconds = 1000;
  detail::LimitGuard guard(f.options.limits, nullptr, f.statistics);
  const detail::EngineInput in{f.compiled, f.generator, f.options, guard, f.context, f.settings};
  std::uint64_t endless_checks = 0;
  std::uint64_t worked = 0;
  const std::vector<detail::Stage> stages{
      {"endless", [&](const detail::EngineInput& s) { return endless(s, endless_checks); }, 0.001},
      {"steady",
       [&](const detail::EngineInput& s) {
         detail::Outcome o;
         // Each check may pause; the loop variable lives on this stage's own stack across the pauses.
         for (worked = 0; worked < 3'000'000; ++worked)
           if (auto limit = s.guard.check([] { return std::size_t{0}; })) {
             o.status = *limit;
             return o;
           }
         o.status = Status::solved;
         return o;
       },
       0.001}};
  const detail::Outcome outcome = detail::run_interleaved(in, stages);
  EXPECT_EQ(outcome.status, Status::solved);
  EXPECT_EQ(worked, 3'000'000U);
  ASSERT_EQ(outcome.stages.size(), 2U);
  EXPECT_GE(outcome.stages[1].turns, 1U);
}

TEST(Interleaving, TimeLimitEndsEveryStage) {
  Fixture f;
  f.options.limits.time_seconds = 0.05;
  detail::LimitGuard guard(f.options.limits, nullptr, f.statistics);
  const detail::EngineInput in{f.compiled, f.generator, f.options, guard, f.context, f.settings};
  std::uint64_t a = 0, b = 0;
  const std::vector<detail::Stage> stages{{"a", [&](const detail::EngineInput& s) { return endless(s, a); }, 0.01},
                                          {"b", [&](const detail::EngineInput& s) { return endless(s, b); }, 0.01}};
  const detail::Outcome outcome = detail::run_interleaved(in, stages);
  EXPECT_EQ(outcome.status, Status::time_limit);
  ASSERT_EQ(outcome.stages.size(), 2U);
  EXPECT_GT(a, 0U);
  EXPECT_GT(b, 0U);
}

TEST(Interleaving, AutoOnOrderedGoalsNeedsOnlyTheAgenda) {
  // The conditional articulated model: the agenda stage solves it within its first slice, no other stage starts.
  const std::string conditional = [] {
    std::ifstream in(testing::source_path("domains/articulated/conditional-domain.pddl"));
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }();
  const auto problem = testing::random_articulated_problem(true, 6, 30, 7);
  const testing::LoadedTask loaded = testing::load_task_strings(conditional, problem.text);
  SearchOptions options;
  options.limits.time_seconds = 60;
  const SearchResult result = solve(loaded.task, options);
  ASSERT_EQ(result.status, Status::solved) << result.message;
  EXPECT_EQ(result.engine, "agenda");
  ASSERT_EQ(result.stages.size(), 1U);
  EXPECT_EQ(result.stages[0].turns, 1U);
  EXPECT_TRUE(testing::validate_plan(loaded, result.plan).valid);
}

}  // namespace
}  // namespace artiplan::search
