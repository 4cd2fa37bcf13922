// Preconditions and goals with full ADL: or, imply, exists, forall (with and without an implication),
// either-types, constants, equality; and the ground explanation of what is false.

#include <gtest/gtest.h>

#include "plan_test_support.hpp"

namespace artiplan::plan {
namespace {

const char* const adl_domain_text = R"(
(define (domain adl)
  (:requirements :adl)
  (:types room door - object key card - pass)
  (:constants master - key)
  (:predicates (at ?r - room) (opens ?p - pass ?d - door) (have ?p - pass) (link ?d - door ?from ?to - room)
               (alarm) (visited ?r - room))
  (:action walk
    :parameters (?d - door ?from ?to - room)
    :precondition (and (at ?from) (link ?d ?from ?to)
                       (exists (?p - pass) (and (have ?p) (opens ?p ?d)))
                       (or (not (alarm)) (have master)))
    :effect (and (not (at ?from)) (at ?to) (visited ?to)))
  (:action take
    :parameters (?p - (either key card))
    :precondition (imply (alarm) (= ?p master))
    :effect (have ?p))
  (:action check
    :parameters ()
    :precondition (forall (?r - room) (imply (not (at ?r)) (visited ?r)))
    :effect (alarm))
  (:action trip
    :parameters ()
    :effect (alarm))
  (:action check-all
    :parameters ()
    :precondition (forall (?r - room) (visited ?r))
    :effect (alarm)))
)";

const char* const adl_problem_text = R"(
(define (problem adl-1)
  (:domain adl)
  (:objects hall kitchen cellar - room d1 d2 - door k1 - key c1 - card)
  (:init (at hall) (link d1 hall kitchen) (link d2 kitchen cellar) (opens k1 d1) (opens c1 d2) (opens master d2))
  (:goal (and (at cellar) (exists (?r - room) (and (visited ?r) (not (at ?r)))))))
)";

testing::LoadedTask task() {
  return testing::load_task(adl_domain_text, adl_problem_text);
}

TEST(AdlConditions, ValidPlanThroughExistsOrAndEither) {
  const ValidationResult r =
      testing::validate_text(task(), "(take k1)\n(take c1)\n(walk d1 hall kitchen)\n(walk d2 kitchen cellar)\n");
  EXPECT_TRUE(r.valid) << r.summary();
}

TEST(AdlConditions, ExistsWithoutWitnessIsPrintedWithParametersSubstituted) {
  const ValidationResult r = testing::validate_text(task(), "(take c1)\n(walk d1 hall kitchen)\n");
  EXPECT_EQ(r.failure, Failure::precondition_false);
  EXPECT_EQ(r.failed_step, 2U);
  EXPECT_EQ(r.failed_condition, "(exists (?p - pass) (and (have ?p) (opens ?p d1)))");
}

TEST(AdlConditions, ImplicationWithEquality) {
  const ValidationResult r = testing::validate_text(task(), "(take k1)\n(walk d1 hall kitchen)\n(trip)\n(take c1)\n");
  EXPECT_EQ(r.failure, Failure::precondition_false) << r.summary();
  EXPECT_EQ(r.failed_step, 4U);
  EXPECT_EQ(r.failed_condition, "(= c1 master)");
}

TEST(AdlConditions, ForallCounterexampleIsNamed) {
  const ValidationResult r = testing::validate_text(task(), "(check-all)\n");
  EXPECT_EQ(r.failure, Failure::precondition_false);
  EXPECT_EQ(r.failed_condition, "(visited hall)");
  EXPECT_NE(r.reason.find("for ?r = hall"), std::string::npos) << r.reason;
}

TEST(AdlConditions, ForallWithImplicationSkipsWhatTheAntecedentExcludes) {
  const ValidationResult r = testing::validate_text(task(), "(check)\n");
  EXPECT_EQ(r.failure, Failure::precondition_false);
  EXPECT_EQ(r.failed_condition, "(visited kitchen)");  // hall is excluded: we are there
}

TEST(AdlConditions, DisjunctionIsPrintedWhole) {
  const ValidationResult r = testing::validate_text(
      task(), "(take k1)\n(walk d1 hall kitchen)\n(take c1)\n(trip)\n(walk d2 kitchen cellar)\n");
  EXPECT_EQ(r.failure, Failure::precondition_false);
  EXPECT_EQ(r.failed_step, 5U);
  EXPECT_EQ(r.failed_condition, "(or (not (alarm)) (have master))");
}

TEST(AdlConditions, EitherParameterRejectsOtherTypes) {
  const ValidationResult r = testing::validate_text(task(), "(take hall)\n");
  EXPECT_EQ(r.failure, Failure::wrong_type);
  EXPECT_NE(r.reason.find("hall is of type room, not (either key card)"), std::string::npos) << r.reason;
}

TEST(AdlConditions, ConstantsAreObjects) {
  const ValidationResult r = testing::validate_text(task(), "(take master)\n(take c1)\n(walk d1 hall kitchen)\n");
  EXPECT_EQ(r.failure, Failure::precondition_false);
  EXPECT_EQ(r.failed_step, 3U);  // master opens d2 only
}

TEST(AdlConditions, QuantifiedGoalExplained) {
  const ValidationResult r = testing::validate_text(task(), "");
  EXPECT_EQ(r.failure, Failure::goal_unmet);
  EXPECT_EQ(r.failed_condition, "(at cellar)");
}

}  // namespace
}  // namespace artiplan::plan
