// The bundled articulated-object models (domains/articulated) with hand-checked two-step plans.

#include <gtest/gtest.h>

#include <algorithm>

#include "plan_test_support.hpp"

namespace artiplan::plan {
namespace {

using Atoms = std::vector<std::string>;

testing::LoadedTask model(const std::string& name) {
  return testing::load_task_files(testing::bundled_domain_file("articulated/" + name + "-domain.pddl"),
                                  testing::bundled_domain_file("articulated/" + name + "-3joints-90.pddl"));
}

Atoms angles(const StateSnapshot& state) {
  Atoms result;
  std::copy_if(state.atoms.begin(), state.atoms.end(), std::back_inserter(result),
               [](const std::string& a) { return a.rfind("(angle-joint ", 0) == 0; });
  return result;
}

ValidationResult run(const testing::LoadedTask& task, const std::string& plan) {
  ValidationOptions options;
  options.keep_trace = true;
  return testing::validate_text(task, plan, options);
}

TEST(ArticulatedBasic, TwoStepPlanChangesOneJointEach) {
  const ValidationResult r = run(model("basic"), "(increase-angle l0 l1 j1 d0 d90)\n(decrease-angle l3 l2 j3 d0 d270)\n");
  EXPECT_TRUE(r.valid) << r.summary();
  EXPECT_EQ(r.cost, 2.0);
  ASSERT_EQ(r.states.size(), 3U);
  EXPECT_EQ(angles(r.states[0]), (Atoms{"(angle-joint d0 j1)", "(angle-joint d0 j2)", "(angle-joint d0 j3)"}));
  EXPECT_EQ(angles(r.states[1]), (Atoms{"(angle-joint d0 j2)", "(angle-joint d0 j3)", "(angle-joint d90 j1)"}));
  EXPECT_EQ(angles(r.states[2]), (Atoms{"(angle-joint d0 j2)", "(angle-joint d270 j3)", "(angle-joint d90 j1)"}));
}

TEST(ArticulatedBasic, WrongAngleIsAFalsePrecondition) {
  const ValidationResult r = run(model("basic"), "(increase-angle l0 l1 j1 d90 d180)\n");
  EXPECT_EQ(r.failure, Failure::precondition_false);
  EXPECT_EQ(r.failed_condition, "(angle-joint d90 j1)");
}

TEST(ArticulatedBasic, LinkNotAtTheJoint) {
  const ValidationResult r = run(model("basic"), "(increase-angle l0 l2 j1 d0 d90)\n");
  EXPECT_EQ(r.failure, Failure::precondition_false);
  EXPECT_EQ(r.failed_condition, "(connected j1 l2)");
}

TEST(ArticulatedBasic, OneStepShortOfTheGoal) {
  const ValidationResult r = run(model("basic"), "(increase-angle l0 l1 j1 d0 d90)\n");
  EXPECT_EQ(r.failure, Failure::goal_unmet);
  EXPECT_EQ(r.failed_condition, "(angle-joint d270 j3)");
}

TEST(ArticulatedConditional, TwoStepPlanTurnsTheDownstreamChain) {
  const ValidationResult r =
      run(model("conditional"), "(increase-angle l1 l0 j1 d0 d90)\n(decrease-angle l3 l2 j3 d90 d0)\n");
  EXPECT_TRUE(r.valid) << r.summary();
  ASSERT_EQ(r.states.size(), 3U);
  // Turning j1 with l1 as the rotated link turns l1, l2 and l3.
  EXPECT_EQ(angles(r.states[1]), (Atoms{"(angle-joint d90 j1)", "(angle-joint d90 j2)", "(angle-joint d90 j3)"}));
  EXPECT_EQ(angles(r.states[2]), (Atoms{"(angle-joint d0 j3)", "(angle-joint d90 j1)", "(angle-joint d90 j2)"}));
}

TEST(ArticulatedConditional, BothLinkOrdersOfAJointMeanTheSameRotation) {
  const Atoms expected{"(angle-joint d0 j1)", "(angle-joint d90 j2)", "(angle-joint d90 j3)"};
  for (const char* plan : {"(increase-angle l2 l1 j2 d0 d90)\n", "(increase-angle l1 l2 j2 d0 d90)\n"}) {
    const ValidationResult r = run(model("conditional"), plan);
    EXPECT_EQ(r.failure, Failure::goal_unmet) << plan;
    ASSERT_EQ(r.states.size(), 2U) << plan;
    EXPECT_EQ(angles(r.states[1]), expected) << plan;
  }
}

TEST(ArticulatedConditional, DecreaseWrapsAroundAndMovesTheChain) {
  const ValidationResult r = run(model("conditional"), "(decrease-angle l0 l1 j1 d0 d270)\n");
  ASSERT_EQ(r.states.size(), 2U) << r.summary();
  EXPECT_EQ(angles(r.states[1]), (Atoms{"(angle-joint d270 j1)", "(angle-joint d270 j2)", "(angle-joint d270 j3)"}));
}

}  // namespace
}  // namespace artiplan::plan
