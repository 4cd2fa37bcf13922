// Faithfulness of the PDDL models to the kinematic model: from random configurations, every applicable grounded
// action's successor — computed by the planner's own successor generator and by the lifted validator — decodes
// to exactly the configuration apply_rotation computes for that physical rotation. Both models.

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "artiplan/articulated/decoding.hpp"
#include "artiplan/plan/validator.hpp"
#include "artiplan/search/state_space.hpp"
#include "artiplan/task/grounder.hpp"
#include "test_support.hpp"

namespace artiplan::articulated {
namespace {

struct Instance {
  Model model;
  ProblemSpec spec;
  pddl::Problem problem;
  DecodedProblem decoded;
};

Instance random_instance(Model model, Random& random) {
  static const int granularities[] = {90, 60, 120, 45, 180};
  Instance instance{model, {}, {}, {}};
  ProblemSpec& spec = instance.spec;
  spec.joints = 1 + random.below(5);
  spec.granularity_deg = granularities[random.below(5)];
  const int per_turn = 360 / spec.granularity_deg;
  for (std::size_t i = 0; i < spec.joints; ++i) {
    spec.initial_steps.push_back(static_cast<int>(random.below(per_turn)));
    spec.goal_steps.push_back(static_cast<int>(random.below(per_turn)));
  }
  instance.problem = testing::parse(model, encode_problem(model, spec));
  instance.decoded = decode_problem(testing::domain(model), instance.problem);
  return instance;
}

// The physical rotation an action names, read from its arguments (not through decode_plan).
Rotation rotation_named(const Instance& instance, const std::string& action, const std::vector<std::string>& args) {
  const auto& joints = instance.decoded.joint_names;
  const auto joint = std::find(joints.begin(), joints.end(), args.at(2));
  EXPECT_NE(joint, joints.end());
  return Rotation{static_cast<std::size_t>(joint - joints.begin()) + 1, action == "increase-angle" ? 1 : -1,
                  static_cast<double>(instance.spec.granularity_deg)};
}

std::vector<std::string> fact_names(const task::Task& task, const std::vector<task::FactId>& facts) {
  std::vector<std::string> names;
  for (task::FactId f : facts) names.push_back(task.fact(f).name);
  return names;
}

void check_every_applicable_action(const Instance& instance) {
  const pddl::Domain& domain = testing::domain(instance.model);
  task::GroundingOptions options;
  options.merge_duplicate_operators = false;  // both link orderings of every rotation must be checked
  const task::Task task = task::ground(domain, instance.problem, options);
  search::StateSpace space(task);
  const auto initial = space.initial_state();
  const std::vector<double>& before = instance.decoded.initial_absolute;
  ASSERT_EQ(decode_state(instance.decoded, fact_names(task, space.true_facts(initial))), before);

  std::vector<task::OperatorId> applicable;
  space.applicable_operators(initial, applicable);
  plan::PlanExecutor executor(domain, instance.problem);
  ASSERT_TRUE(executor.ok()) << executor.error();

  // Per joint: both directions, each in both link orderings.
  std::map<std::pair<std::size_t, int>, std::set<std::string>> groundings;
  for (task::OperatorId op : applicable) {
    const task::OperatorView view = task.op(op);
    const std::string action(view.name);
    const std::vector<std::string> args(view.arguments.begin(), view.arguments.end());
    const std::string label = task.operator_label(op);
    const Rotation rotation = rotation_named(instance, action, args);
    const std::vector<double> expected = apply_rotation(before, rotation);
    groundings[{rotation.joint, rotation.direction}].insert(args[0] + "," + args[1]);

    const auto successor = space.successor(initial, op);
    EXPECT_EQ(decode_state(instance.decoded, fact_names(task, space.true_facts(successor))), expected)
        << "successor generator, " << label;

    executor.reset();
    const auto outcome = executor.apply(plan::PlanStep{action, args, {}});
    ASSERT_TRUE(outcome.applied()) << label << ": " << outcome.reason;
    EXPECT_EQ(decode_state(instance.decoded, executor.state().atoms), expected) << "validator, " << label;

    const auto decoded = decode_plan(instance.decoded, {{action, args, {}}});
    EXPECT_EQ(decoded.at(0).absolute_after, expected) << "decode_plan, " << label;
    EXPECT_EQ(decoded.at(0).rotation.joint, rotation.joint);
  }
  EXPECT_EQ(applicable.size(), 4 * instance.spec.joints) << "expected 2 directions x 2 link orderings per joint";
  EXPECT_EQ(groundings.size(), 2 * instance.spec.joints);
  for (const auto& [rotation, orderings] : groundings) EXPECT_EQ(orderings.size(), 2u);
}

TEST(Faithfulness, BasicModel) {
  Random random(101);
  for (int trial = 0; trial < 25; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    check_every_applicable_action(random_instance(Model::basic, random));
  }
}

TEST(Faithfulness, ConditionalModel) {
  Random random(202);
  for (int trial = 0; trial < 25; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    check_every_applicable_action(random_instance(Model::conditional, random));
  }
}

// Along a random walk too, so that states away from the initial one are covered (successors of successors).
TEST(Faithfulness, RandomWalksInBothModels) {
  Random random(303);
  for (Model model : {Model::basic, Model::conditional}) {
    for (int trial = 0; trial < 6; ++trial) {
      const Instance instance = random_instance(model, random);
      const task::Task task = task::ground(testing::domain(model), instance.problem);
      search::StateSpace space(task);
      auto state = space.initial_state();
      std::vector<double> configuration = instance.decoded.initial_absolute;
      plan::PlanExecutor executor(testing::domain(model), instance.problem);
      std::vector<task::OperatorId> applicable;
      for (int step = 0; step < 30; ++step) {
        space.applicable_operators(state, applicable);
        ASSERT_FALSE(applicable.empty());
        const task::OperatorId op = applicable[random.below(applicable.size())];
        const task::OperatorView view = task.op(op);
        const std::vector<std::string> args(view.arguments.begin(), view.arguments.end());
        configuration = apply_rotation(configuration, rotation_named(instance, std::string(view.name), args));
        state = space.successor(state, op);
        ASSERT_TRUE(executor.apply(plan::PlanStep{std::string(view.name), args, {}}).applied());
        ASSERT_EQ(decode_state(instance.decoded, fact_names(task, space.true_facts(state))), configuration)
            << to_string(model) << " step " << step;
        ASSERT_EQ(decode_state(instance.decoded, executor.state().atoms), configuration);
      }
    }
  }
}

}  // namespace
}  // namespace artiplan::articulated
