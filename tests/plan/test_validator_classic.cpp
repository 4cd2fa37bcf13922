// The validator on the small classic fixtures of tests/data/plan: valid plans, and every kind of broken plan
// rejected at the right step for the right reason.

#include <gtest/gtest.h>

#include "plan_test_support.hpp"

namespace artiplan::plan {
namespace {

using testing::data_file;
using testing::load_task_files;
using testing::validate_text;

TEST(ValidatorBlocksworld, AcceptsTheFixturePlan) {
  const testing::LoadedTask task = testing::blocksworld();
  const ValidationResult result =
      validate(task.domain, task.problem, testing::plan_file(data_file("blocksworld-plan.txt")));
  EXPECT_TRUE(result.valid) << result.summary();
  EXPECT_EQ(result.failure, Failure::none);
  EXPECT_EQ(result.length, 6U);
  EXPECT_EQ(result.steps_applied, 6U);
  EXPECT_EQ(result.cost, 6.0);  // no metric: unit cost
  EXPECT_FALSE(result.has_metric);
  EXPECT_EQ(result.summary(), "valid: 6 steps, cost 6");
}

TEST(ValidatorBlocksworld, UnknownAction) {
  const ValidationResult r = validate_text(testing::blocksworld(), "(unstack c a)\n(drop c)\n");
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.failure, Failure::unknown_action);
  EXPECT_EQ(r.failed_step, 2U);
  EXPECT_EQ(r.failed_action, "(drop c)");
  EXPECT_NE(r.reason.find("unknown action drop"), std::string::npos) << r.reason;
  EXPECT_EQ(r.failed_location.line, 2U);
}

TEST(ValidatorBlocksworld, WrongNumberOfArguments) {
  const ValidationResult r = validate_text(testing::blocksworld(), "(unstack c)\n");
  EXPECT_EQ(r.failure, Failure::wrong_arity);
  EXPECT_EQ(r.failed_step, 1U);
  EXPECT_NE(r.reason.find("unstack takes 2 arguments (?x - block ?y - block), not 1"), std::string::npos) << r.reason;
}

TEST(ValidatorBlocksworld, UnknownObject) {
  const ValidationResult r = validate_text(testing::blocksworld(), "(unstack c a)\n(put-down z)\n");
  EXPECT_EQ(r.failure, Failure::unknown_object);
  EXPECT_EQ(r.failed_step, 2U);
  EXPECT_NE(r.reason.find("argument 1 (?x): unknown object z"), std::string::npos) << r.reason;
}

TEST(ValidatorBlocksworld, FalsePreconditionIsPrintedGround) {
  // b is clear and on the table, but the hand holds c after the first step.
  const ValidationResult r = validate_text(testing::blocksworld(), "(unstack c a)\n(pick-up b)\n");
  EXPECT_EQ(r.failure, Failure::precondition_false);
  EXPECT_EQ(r.failed_step, 2U);
  EXPECT_EQ(r.failed_condition, "(handempty)");
  EXPECT_EQ(r.summary(), "invalid: step 2 (pick-up b): precondition (handempty) is false");
  EXPECT_EQ(r.steps_applied, 1U);
}

TEST(ValidatorBlocksworld, FirstFalseConjunctIsReported) {
  const ValidationResult r = validate_text(testing::blocksworld(), "(pick-up a)\n");
  EXPECT_EQ(r.failure, Failure::precondition_false);
  EXPECT_EQ(r.failed_condition, "(clear a)");
}

TEST(ValidatorBlocksworld, UnmetGoal) {
  const ValidationResult r =
      validate_text(testing::blocksworld(), "(unstack c a)\n(put-down c)\n(pick-up b)\n(stack b c)\n");
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.failure, Failure::goal_unmet);
  EXPECT_EQ(r.failed_step, 0U);
  EXPECT_EQ(r.steps_applied, 4U);
  EXPECT_EQ(r.failed_condition, "(on a b)");
  EXPECT_NE(r.summary().find("goal (on a b) is not satisfied"), std::string::npos) << r.summary();
}

TEST(ValidatorBlocksworld, EmptyPlanChecksTheGoalOnTheInitialState) {
  const ValidationResult r = validate_text(testing::blocksworld(), "");
  EXPECT_EQ(r.failure, Failure::goal_unmet);
  EXPECT_EQ(r.length, 0U);
}

TEST(ValidatorBlocksworld, TraceHoldsEveryState) {
  ValidationOptions options;
  options.keep_trace = true;
  const ValidationResult r = validate_text(testing::blocksworld(), "(unstack c a)\n(put-down c)\n", options);
  ASSERT_EQ(r.states.size(), 3U);
  EXPECT_EQ(r.states[0].atoms, (std::vector<std::string>{"(clear b)", "(clear c)", "(handempty)", "(on c a)",
                                                         "(ontable a)", "(ontable b)"}));
  EXPECT_EQ(r.states[1].atoms,
            (std::vector<std::string>{"(clear a)", "(clear b)", "(holding c)", "(ontable a)", "(ontable b)"}));
  EXPECT_EQ(r.states[2].atoms, (std::vector<std::string>{"(clear a)", "(clear b)", "(clear c)", "(handempty)",
                                                         "(ontable a)", "(ontable b)", "(ontable c)"}));
  EXPECT_TRUE(r.states[2].derived.empty());
}

TEST(ValidatorBriefcase, ConditionalEffectsMoveWhatIsInside) {
  const testing::LoadedTask task =
      load_task_files(data_file("briefcase-domain.pddl"), data_file("briefcase-problem.pddl"));
  ValidationOptions options;
  options.keep_trace = true;
  const ValidationResult r =
      validate(task.domain, task.problem, testing::plan_file(data_file("briefcase-plan.txt")), options);
  EXPECT_TRUE(r.valid) << r.summary();
  ASSERT_EQ(r.states.size(), 4U);
  EXPECT_EQ(r.states[2].atoms, (std::vector<std::string>{"(at dictionary office)", "(at paycheck home)",
                                                         "(at-bc office)", "(in dictionary)"}));
}

TEST(ValidatorBriefcase, NegatedGoalIsChecked) {
  const testing::LoadedTask task =
      load_task_files(data_file("briefcase-domain.pddl"), data_file("briefcase-problem.pddl"));
  const ValidationResult r = validate_text(task, "(put-in dictionary home)\n(move home office)\n");
  EXPECT_EQ(r.failure, Failure::goal_unmet);
  EXPECT_EQ(r.failed_condition, "(not (in dictionary))");
}

TEST(ValidatorBriefcase, EqualityInPreconditions) {
  const testing::LoadedTask task =
      load_task_files(data_file("briefcase-domain.pddl"), data_file("briefcase-problem.pddl"));
  const ValidationResult r = validate_text(task, "(move home home)\n");
  EXPECT_EQ(r.failure, Failure::precondition_false);
  EXPECT_EQ(r.failed_condition, "(not (= home home))");
}

TEST(ValidatorBriefcase, ArgumentOfTheWrongType) {
  const testing::LoadedTask task =
      load_task_files(data_file("briefcase-domain.pddl"), data_file("briefcase-problem.pddl"));
  const ValidationResult r = validate_text(task, "(put-in home dictionary)\n");
  EXPECT_EQ(r.failure, Failure::wrong_type);
  EXPECT_EQ(r.failed_step, 1U);
  EXPECT_NE(r.reason.find("argument 1 (?o): home is of type location, not portable"), std::string::npos) << r.reason;
}

TEST(ValidatorDerived, StratifiedDerivedPredicatesOnEveryState) {
  const testing::LoadedTask task = load_task_files(data_file("derived-domain.pddl"), data_file("derived-problem.pddl"));
  ValidationOptions options;
  options.keep_trace = true;
  const ValidationResult r =
      validate(task.domain, task.problem, testing::plan_file(data_file("derived-plan.txt")), options);
  EXPECT_TRUE(r.valid) << r.summary();
  ASSERT_EQ(r.states.size(), 4U);
  EXPECT_EQ(r.states[0].derived, (std::vector<std::string>{"(above b a)", "(above c a)", "(above c b)", "(covered a)",
                                                           "(covered b)", "(free c)"}));
  EXPECT_EQ(r.states[0].atoms, (std::vector<std::string>{"(clear c)", "(on b a)", "(on c b)", "(ontable a)"}));
  // After everything is on the table nothing is above anything: every derived atom was retracted.
  EXPECT_EQ(r.states[2].derived, (std::vector<std::string>{"(free a)", "(free b)", "(free c)"}));
  EXPECT_EQ(r.states[3].derived, (std::vector<std::string>{"(above a c)", "(covered c)", "(free a)", "(free b)"}));
}

TEST(ValidatorDerived, FalseDerivedPreconditionIsReported) {
  const testing::LoadedTask task = load_task_files(data_file("derived-domain.pddl"), data_file("derived-problem.pddl"));
  const ValidationResult r = validate_text(task, "(move-to-table b a)\n");
  EXPECT_EQ(r.failure, Failure::precondition_false);
  EXPECT_EQ(r.failed_condition, "(free b)");
}

TEST(ValidatorCosts, SumsTheIncreasesWithTheNumericInit) {
  const testing::LoadedTask task = load_task_files(data_file("costs-domain.pddl"), data_file("costs-problem.pddl"));
  const ValidationResult r = validate(task.domain, task.problem, testing::plan_file(data_file("costs-plan.txt")));
  EXPECT_TRUE(r.valid) << r.summary();
  EXPECT_TRUE(r.has_metric);
  EXPECT_DOUBLE_EQ(r.cost, 8.5);
  EXPECT_EQ(r.summary(), "valid: 3 steps, cost 8.5");
}

TEST(ValidatorCosts, UndefinedCostFluentFailsTheStep) {
  const testing::LoadedTask task = load_task_files(data_file("costs-domain.pddl"), data_file("costs-problem.pddl"));
  const ValidationResult r = validate_text(task, "(honk a)\n(drive a c)\n");
  EXPECT_EQ(r.failure, Failure::undefined_fluent);
  EXPECT_EQ(r.failed_step, 2U);
  EXPECT_EQ(r.failed_condition, "(length a c)");
  EXPECT_DOUBLE_EQ(r.cost, 1.0);
}

TEST(ValidatorCosts, WithoutAMetricEveryStepCostsOne) {
  testing::LoadedTask task = load_task_files(data_file("costs-domain.pddl"), data_file("costs-problem.pddl"));
  task.problem.metric.reset();
  const ValidationResult r = validate(task.domain, task.problem, testing::plan_file(data_file("costs-plan.txt")));
  EXPECT_TRUE(r.valid) << r.summary();
  EXPECT_FALSE(r.has_metric);
  EXPECT_DOUBLE_EQ(r.cost, 3.0);
}

}  // namespace
}  // namespace artiplan::plan
