// Time limits on large conditional tasks: one LM-cut or hFF evaluation over ~40 000 conditional effects is
// expensive, so the limit is watched inside the evaluations (the heuristic interrupt), per generated successor,
// and during grounding. The timing assertions only bound the overshoot loosely (seconds, where the unfixed
// search ran tens of seconds past the limit); the rest is deterministic.

#include <gtest/gtest.h>

#include <vector>

#include "articulated_problems.hpp"
#include "artiplan/search/heuristic.hpp"
#include "artiplan/task/grounder.hpp"
#include "search_test_support.hpp"

namespace artiplan::search {
namespace {

/// 50 joints at 90° in the conditional model (39 200 conditional effects), from straight to a random shape.
testing::ArticulatedProblem large_conditional_problem() {
  std::vector<int> initial(50, 0), goal(50);
  for (std::size_t i = 0; i < goal.size(); ++i) goal[i] = static_cast<int>((i * 7 + i / 3) % 4);
  return testing::articulated_problem(true, initial, goal, 90);
}

const testing::LoadedTask& large_task() {
  static const testing::LoadedTask loaded =
      testing::load_task_strings(testing::conditional_domain_text(), large_conditional_problem().text);
  return loaded;
}

std::vector<task::FactId> initial_facts(const task::Task& t) {
  return {t.initial_facts().begin(), t.initial_facts().end()};  // no axioms in this model
}

TEST(HeuristicInterrupt, StopsTheEvaluationAndOtherwiseChangesNothing) {
  const task::Task& t = large_task().task;
  ASSERT_GT(t.num_conditional_effects(), 30000U);
  const std::vector<task::FactId> facts = initial_facts(t);
  for (const char* name : {"ff", "add", "max", "lmcut"}) {
    auto h = make_heuristic(name, t, true);
    ASSERT_TRUE(h) << name;
    const std::int64_t value = h->evaluate(facts);
    EXPECT_FALSE(h->interrupted()) << name;
    ASSERT_GT(value, 0) << name;
    ASSERT_NE(value, Heuristic::dead_end) << name;

    int asked = 0;
    h->set_interrupt([&asked] {
      ++asked;
      return false;
    });
    EXPECT_EQ(h->evaluate(facts), value) << name;
    EXPECT_FALSE(h->interrupted()) << name;
    EXPECT_GT(asked, 0) << name << ": the interrupt is never asked";

    h->set_interrupt([] { return true; });
    h->evaluate(facts);
    EXPECT_TRUE(h->interrupted()) << name;

    h->set_interrupt({});
    EXPECT_EQ(h->evaluate(facts), value) << name << ": an interrupted evaluation left state behind";
    EXPECT_FALSE(h->interrupted()) << name;
  }
}

TEST(TimeLimit, HonouredOnALargeConditionalTask) {
  const task::Task& t = large_task().task;
  constexpr double limit = 0.3;
  for (const char* name : {"astar", "gbfs", "wastar", "lazy-gbfs", "auto"}) {
    SearchOptions options;
    options.engine = name;
    options.limits.time_seconds = limit;
    const SearchResult r = solve(t, options);
    if (std::string(name) == "astar") {
      EXPECT_EQ(r.status, Status::time_limit) << r.message;
    }
    ASSERT_TRUE(r.status == Status::time_limit || r.status == Status::solved) << name << ": " << r.message;
    // Generous (sanitizer builds, a loaded machine); before the fix A* overshot a 5 s limit by 200 s.
    if (r.status == Status::time_limit) {
      EXPECT_LT(r.statistics.search_seconds, limit + 2.0) << name;
    }
  }
}

TEST(TimeLimit, ATinyLimitStopsBeforeTheFirstExpansion) {
  const task::Task& t = large_task().task;
  for (const char* name : {"astar", "gbfs", "bfws", "auto"}) {
    SearchOptions options;
    options.engine = name;
    options.limits.time_seconds = 1e-9;
    options.decompose = false;
    const SearchResult r = solve(t, options);
    EXPECT_EQ(r.status, Status::time_limit) << name << ": " << r.message;
    EXPECT_LE(r.statistics.expanded, 1U) << name;
  }
}

TEST(TimeLimit, GroundingStopsWhenAsked) {
  const pddl::Domain domain = pddl::load_domain_string(testing::conditional_domain_text());
  const pddl::Problem problem = pddl::load_problem_string(large_conditional_problem().text, domain);
  task::GroundingOptions options;
  options.stop = [] { return true; };
  EXPECT_THROW(task::ground(domain, problem, options), task::TimeLimitError);

  int asked = 0;
  options.stop = [&asked] {
    ++asked;
    return false;
  };
  const task::Task t = task::ground(domain, problem, options);
  EXPECT_GT(asked, 3);
  EXPECT_EQ(t.num_operators(), large_task().task.num_operators());
  EXPECT_EQ(t.num_conditional_effects(), large_task().task.num_conditional_effects());
}

}  // namespace
}  // namespace artiplan::search
