// The closed-form optimum against breadth-first search, and every engine's plans validated and decoded.

#include <gtest/gtest.h>

#include "artiplan/articulated/decoding.hpp"
#include "artiplan/plan/validator.hpp"
#include "artiplan/search/search.hpp"
#include "artiplan/task/grounder.hpp"
#include "test_support.hpp"

namespace artiplan::articulated {
namespace {

struct Solved {
  search::SearchResult result;
  plan::Plan plan;
};

Solved solve(const task::Task& task, const std::string& engine) {
  search::SearchOptions options;
  options.engine = engine;
  options.limits.time_seconds = 20;  // a safety net only; these tasks take milliseconds
  Solved solved{search::solve(task, options), {}};
  for (task::OperatorId op : solved.result.plan) {
    const task::OperatorView view = task.op(op);
    solved.plan.push_back(plan::PlanStep{std::string(view.name), {view.arguments.begin(), view.arguments.end()}, {}});
  }
  return solved;
}

// The configuration a decoded plan ends in must be the goal (all joints are given in generated goals).
void expect_reaches_goal(const DecodedProblem& decoded, const plan::Plan& plan) {
  const auto steps = decode_plan(decoded, plan);
  const std::vector<double> final_configuration =
      steps.empty() ? decoded.initial_absolute : steps.back().absolute_after;
  EXPECT_EQ(final_configuration, decoded.goal_absolute);
}

TEST(Optimum, MatchesBreadthFirstSearchOnSmallObjects) {
  Random seeds(55);
  const struct {
    std::size_t joints;
    int delta;
  } grid[] = {{1, 90}, {2, 90}, {3, 90}, {4, 90}, {2, 60}, {3, 60}, {3, 120}, {2, 45}, {2, 30}};
  for (Model model : {Model::basic, Model::conditional}) {
    for (const auto& size : grid) {
      GeneratorOptions options;
      options.model = model;
      options.joints = size.joints;
      options.granularity_deg = size.delta;
      options.seed = seeds.next();
      options.initial = InitialShape::random;
      options.distribution = Distribution::uniform;
      const ProblemSpec spec = generate_spec(options);
      const pddl::Problem problem = testing::parse(model, encode_problem(model, spec));
      const DecodedProblem decoded = decode_problem(testing::domain(model), problem);
      const std::size_t optimum = optimal_plan_length(decoded.initial_absolute, decoded.goal_absolute, size.delta);
      const Solved bfs = solve(task::ground(testing::domain(model), problem), "bfs");
      ASSERT_EQ(bfs.result.status, search::Status::solved) << bfs.result.message;
      EXPECT_EQ(bfs.result.plan.size(), optimum) << to_string(model) << " " << size.joints << "x" << size.delta;
      expect_reaches_goal(decoded, bfs.plan);
    }
  }
}

TEST(Engines, EveryEnginesPlansAreValidOnASmallGrid) {
  const struct {
    std::size_t joints;
    int delta;
  } grid[] = {{3, 90}, {5, 90}, {4, 60}};
  for (Model model : {Model::basic, Model::conditional}) {
    for (const auto& size : grid) {
      GeneratorOptions options;
      options.model = model;
      options.joints = size.joints;
      options.granularity_deg = size.delta;
      options.seed = 1000 + size.joints;
      const pddl::Problem problem = testing::parse(model, generate_problem(options));
      const DecodedProblem decoded = decode_problem(testing::domain(model), problem);
      const std::size_t optimum = optimal_plan_length(decoded.initial_absolute, decoded.goal_absolute, size.delta);
      const task::Task task = task::ground(testing::domain(model), problem);
      for (const search::EngineInfo& engine : search::engines()) {
        SCOPED_TRACE(engine.name + " on " + to_string(model) + " " + std::to_string(size.joints) + "x" +
                     std::to_string(size.delta));
        const Solved solved = solve(task, engine.name);
        // IW and SIW are incomplete (their descriptions say so): they may fail, but a plan they return must be valid.
        const bool incomplete = engine.description.find("incomplete") != std::string::npos;
        if (incomplete && solved.result.status != search::Status::solved) continue;
        ASSERT_EQ(solved.result.status, search::Status::solved) << solved.result.message;
        const plan::ValidationResult validation = plan::validate(testing::domain(model), problem, solved.plan);
        EXPECT_TRUE(validation.valid) << validation.summary();
        expect_reaches_goal(decoded, solved.plan);
        EXPECT_GE(solved.plan.size(), optimum);
        if (engine.optimal) {
          EXPECT_EQ(solved.plan.size(), optimum);
        }
      }
    }
  }
}

// The goal agenda searches each stage breadth-first over the operators relevant to it, so on the conditional model
// (stages base to tip, each stage one joint) every stage's sub-plan is optimal and so is the whole plan.
TEST(Agenda, PlansReachTheClosedFormOptimum) {
  for (std::uint64_t seed : {1, 2, 3, 4}) {
    for (InitialShape shape : {InitialShape::straight, InitialShape::random}) {
      GeneratorOptions options;
      options.model = Model::conditional;
      options.joints = 12;
      options.granularity_deg = 30;
      options.seed = seed;
      options.initial = shape;
      const pddl::Problem problem = testing::parse(Model::conditional, generate_problem(options));
      const DecodedProblem decoded = decode_problem(testing::domain(Model::conditional), problem);
      const Solved solved = solve(task::ground(testing::domain(Model::conditional), problem), "agenda");
      ASSERT_EQ(solved.result.status, search::Status::solved) << solved.result.message;
      EXPECT_TRUE(plan::validate(testing::domain(Model::conditional), problem, solved.plan).valid);
      expect_reaches_goal(decoded, solved.plan);
      EXPECT_EQ(solved.result.plan.size(), optimal_plan_length(decoded.initial_absolute, decoded.goal_absolute, 30))
          << "seed " << seed;
    }
  }
}

}  // namespace
}  // namespace artiplan::articulated
