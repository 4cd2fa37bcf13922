// PlanExecutor (step-by-step use) and tasks the validator must refuse rather than evaluate.

#include <gtest/gtest.h>

#include "plan_test_support.hpp"

namespace artiplan::plan {
namespace {

TEST(PlanExecutor, FailedStepLeavesTheStateUnchangedAndResetRestarts) {
  const testing::LoadedTask task = testing::blocksworld();
  PlanExecutor executor(task.domain, task.problem);
  ASSERT_TRUE(executor.ok()) << executor.error();
  const StateSnapshot initial = executor.state();
  EXPECT_FALSE(executor.apply(PlanStep{"pick-up", {"a"}, {}}).applied());
  EXPECT_EQ(executor.state().atoms, initial.atoms);
  EXPECT_EQ(executor.cost(), 0.0);
  EXPECT_TRUE(executor.apply(PlanStep{"unstack", {"c", "a"}, {}}).applied());
  EXPECT_NE(executor.state().atoms, initial.atoms);
  EXPECT_EQ(executor.cost(), 1.0);
  std::string unmet;
  EXPECT_FALSE(executor.goal_holds(&unmet));
  EXPECT_EQ(unmet, "(on a b)");
  executor.reset();
  EXPECT_EQ(executor.state().atoms, initial.atoms);
  EXPECT_EQ(executor.cost(), 0.0);
}

TEST(PlanExecutor, FreeVariableMakesTheTaskInvalid) {
  testing::LoadedTask task = testing::blocksworld();
  task.domain.actions[0].precondition.children[0].atom.arguments[0].name = "?nowhere";
  const ValidationResult r = validate(task.domain, task.problem, {});
  EXPECT_EQ(r.failure, Failure::invalid_task);
  EXPECT_NE(r.reason.find("action pick-up: variable ?nowhere is not bound"), std::string::npos) << r.reason;
  EXPECT_NE(r.summary().find("cannot validate"), std::string::npos);
}

TEST(PlanExecutor, UnknownConstantMakesTheTaskInvalid) {
  testing::LoadedTask task = testing::blocksworld();
  task.problem.goal.children[0].atom.arguments[1].name = "zz";
  const ValidationResult r = validate(task.domain, task.problem, {});
  EXPECT_EQ(r.failure, Failure::invalid_task);
  EXPECT_NE(r.reason.find("goal: unknown constant zz"), std::string::npos) << r.reason;
}

TEST(PlanExecutor, NegativeCycleOfDerivedPredicatesIsRefused) {
  testing::LoadedTask task =
      testing::load_task_files(testing::data_file("derived-domain.pddl"), testing::data_file("derived-problem.pddl"));
  // Make `covered` depend on `free`, which is its own negation.
  pddl::DerivedPredicate& covered = task.domain.derived_predicates[1];
  covered.body.children[0].atom.predicate = "free";
  covered.body.children[0].atom.arguments = {pddl::Term{"?y", {}}};
  const ValidationResult r = validate(task.domain, task.problem, {});
  EXPECT_EQ(r.failure, Failure::invalid_task);
  EXPECT_NE(r.reason.find("not stratifiable"), std::string::npos) << r.reason;
}

TEST(PlanExecutor, NumericEffectsOtherThanTotalCostAreUnsupported) {
  testing::LoadedTask task =
      testing::load_task_files(testing::data_file("costs-domain.pddl"), testing::data_file("costs-problem.pddl"));
  task.domain.actions[1].effect.atom.predicate = "fuel";
  const ValidationResult r = validate(task.domain, task.problem, {});
  EXPECT_EQ(r.failure, Failure::unsupported);
}

TEST(PlanExecutor, HandBuiltAstWithoutParser) {
  // (define (domain d) (:predicates (p ?x)) (:action a :parameters (?x) :precondition (not (p ?x)) :effect (p ?x)))
  pddl::Domain domain;
  domain.name = "d";
  domain.predicates.push_back({"p", {{"?x", {}, {}}}, {}});
  pddl::Action action;
  action.name = "a";
  action.parameters = {{"?x", {}, {}}};
  pddl::Condition p_x;
  p_x.kind = pddl::Condition::Kind::atom;
  p_x.atom = {"p", {{"?x", {}}}, {}};
  action.precondition.kind = pddl::Condition::Kind::negation;
  action.precondition.children = {p_x};
  action.effect.kind = pddl::Effect::Kind::add;
  action.effect.atom = p_x.atom;
  domain.actions.push_back(action);
  pddl::Problem problem;
  problem.domain_name = "d";
  problem.objects = {{"o1", {}, {}}, {"o2", {}, {}}};
  problem.goal.kind = pddl::Condition::Kind::forall;
  problem.goal.variables = {{"?y", {}, {}}};
  pddl::Condition p_y = p_x;
  p_y.atom.arguments[0].name = "?y";
  problem.goal.children = {p_y};

  EXPECT_TRUE(validate(domain, problem, {{"a", {"o1"}, {}}, {"a", {"o2"}, {}}}).valid);
  const ValidationResult twice = validate(domain, problem, {{"a", {"o1"}, {}}, {"a", {"o1"}, {}}});
  EXPECT_EQ(twice.failure, Failure::precondition_false);
  EXPECT_EQ(twice.failed_step, 2U);
  EXPECT_EQ(twice.failed_condition, "(not (p o1))");
  const ValidationResult short_plan = validate(domain, problem, {{"a", {"o2"}, {}}});
  EXPECT_EQ(short_plan.failure, Failure::goal_unmet);
  EXPECT_EQ(short_plan.failed_condition, "(p o1)");
  EXPECT_NE(short_plan.reason.find("for ?y = o1"), std::string::npos) << short_plan.reason;
}

}  // namespace
}  // namespace artiplan::plan
