// Plan improvement by plan-neighbourhood graph search: a detour is cut out, a cheaper path through a neighbour
// is found under action costs, every better plan is reported and passes the lifted validator, and a budget too
// small for one round leaves the plan as it was.

#include <gtest/gtest.h>

#include "articulated_problems.hpp"
#include "search/plan_neighbourhood.hpp"
#include "search/search_context.hpp"
#include "search_test_support.hpp"

namespace artiplan::search {
namespace {

/// Everything improve_plan needs for one task.
struct Harness {
  explicit Harness(const task::Task& task)
      : compiled(task), generator(compiled), guard(options.limits, nullptr, statistics), context(compiled, generator) {}
  detail::EngineInput input() { return {compiled, generator, options, guard, context, settings}; }

  SearchOptions options;
  Statistics statistics;
  detail::CompiledTask compiled;
  detail::SuccessorGenerator generator;
  detail::LimitGuard guard;
  detail::EngineSettings settings;  // improve_plan reads no engine option
  detail::SearchContext context;
};

/// An operator applicable in the initial state and one that undoes it (found on the reference model).
std::vector<task::OperatorId> there_and_back(const task::Task& task) {
  const testing::ReferenceModel model(task);
  const testing::FactSet initial = model.initial();
  for (task::OperatorId a : model.applicable(initial)) {
    const testing::FactSet next = model.successor(initial, a);
    for (task::OperatorId b : model.applicable(next))
      if (model.successor(next, b) == initial) return {a, b};
  }
  return {};
}

TEST(PlanNeighbourhood, CutsOutADetour) {
  const testing::ArticulatedProblem problem = testing::articulated_problem(true, {0, 1, 3, 2}, {2, 0, 1, 3}, 90);
  const testing::LoadedTask loaded = testing::load_task_strings(testing::conditional_domain_text(), problem.text);
  SearchOptions bfs;
  bfs.engine = "bfs";
  const SearchResult optimal = solve(loaded.task, bfs);
  ASSERT_EQ(optimal.status, Status::solved);
  ASSERT_EQ(static_cast<int>(optimal.plan.size()), problem.optimal_length);

  std::vector<std::uint32_t> plan = there_and_back(loaded.task);
  ASSERT_EQ(plan.size(), 2u);
  plan.insert(plan.end(), optimal.plan.begin(), optimal.plan.end());
  ASSERT_TRUE(testing::validate_plan(loaded, plan).valid);
  std::int64_t cost = static_cast<std::int64_t>(plan.size());

  Harness harness(loaded.task);
  int reports = 0;
  const auto limit = detail::improve_plan(harness.input(), plan, cost, {}, [&] { ++reports; });
  EXPECT_FALSE(limit.has_value());
  EXPECT_EQ(cost, problem.optimal_length);
  EXPECT_EQ(static_cast<int>(plan.size()), problem.optimal_length);
  EXPECT_GE(reports, 1);
  EXPECT_TRUE(testing::validate_plan(loaded, plan).valid) << testing::validate_plan(loaded, plan).summary();
}

TEST(PlanNeighbourhood, ImprovesCostNotLength) {
  // A direct road costs 10, the way through b costs 1 + 1: b is one step from the plan's first state.
  const std::string domain = R"((define (domain roads)
    (:requirements :strips :typing :action-costs)
    (:types place)
    (:predicates (at ?p - place) (road ?from ?to - place) (highway ?from ?to - place))
    (:functions (total-cost) - number)
    (:action drive
      :parameters (?from ?to - place)
      :precondition (and (at ?from) (road ?from ?to))
      :effect (and (not (at ?from)) (at ?to) (increase (total-cost) 1)))
    (:action toll
      :parameters (?from ?to - place)
      :precondition (and (at ?from) (highway ?from ?to))
      :effect (and (not (at ?from)) (at ?to) (increase (total-cost) 10))))
  )";
  const std::string problem = R"((define (problem trip) (:domain roads)
    (:objects a b c - place)
    (:init (at a) (road a b) (road b c) (highway a c) (= (total-cost) 0))
    (:goal (at c)) (:metric minimize (total-cost))))";
  const testing::LoadedTask loaded = testing::load_task_strings(domain, problem);
  std::vector<std::uint32_t> plan;
  for (task::OperatorId o = 0; o < loaded.task.num_operators(); ++o)
    if (loaded.task.op(o).name == "toll") plan.push_back(o);
  ASSERT_EQ(plan.size(), 1u);
  ASSERT_TRUE(testing::validate_plan(loaded, plan).valid);
  std::int64_t cost = 10;
  Harness harness(loaded.task);
  detail::improve_plan(harness.input(), plan, cost, {});
  EXPECT_EQ(cost, 2);
  ASSERT_EQ(plan.size(), 2u);
  EXPECT_EQ(loaded.task.op(plan[0]).name, "drive");
  EXPECT_TRUE(testing::validate_plan(loaded, plan).valid);
}

TEST(PlanNeighbourhood, ABudgetTooSmallForOneRoundKeepsThePlan) {
  const testing::ArticulatedProblem problem = testing::articulated_problem(true, {0, 1, 3, 2}, {2, 0, 1, 3}, 90);
  const testing::LoadedTask loaded = testing::load_task_strings(testing::conditional_domain_text(), problem.text);
  SearchOptions bfs;
  bfs.engine = "bfs";
  const SearchResult optimal = solve(loaded.task, bfs);
  std::vector<std::uint32_t> plan = there_and_back(loaded.task);
  plan.insert(plan.end(), optimal.plan.begin(), optimal.plan.end());
  const std::vector<std::uint32_t> given = plan;
  std::int64_t cost = static_cast<std::int64_t>(plan.size());
  Harness harness(loaded.task);
  detail::improve_plan(harness.input(), plan, cost, {10, 3});
  EXPECT_EQ(plan, given);
  EXPECT_EQ(cost, static_cast<std::int64_t>(given.size()));
}

}  // namespace
}  // namespace artiplan::search
