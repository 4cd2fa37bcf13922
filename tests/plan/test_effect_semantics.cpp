// Effect semantics: conditions on the state before the action, deletes before adds, nested forall/when,
// forall over an empty set.

#include <gtest/gtest.h>

#include "plan_test_support.hpp"

namespace artiplan::plan {
namespace {

using Atoms = std::vector<std::string>;

// One action per edge case; each test runs one step and looks at the state after it.
const char* const effects_domain_text = R"(
(define (domain effects)
  (:requirements :adl)
  (:types item - object box - item ghost)
  (:constants lid - item)
  (:predicates (p) (q) (r) (marked ?x - item) (red ?x - item) (inside ?x - item ?b - box))
  ; deletes and adds the same atom: it stays true
  (:action both
    :parameters ()
    :effect (and (not (p)) (p)))
  ; a conditional delete and an unconditional add of the same atom
  (:action both-conditional
    :parameters ()
    :effect (and (p) (when (q) (not (p)))))
  ; the condition (p) is read before the action deletes p, and (q) before it adds q
  (:action flip
    :parameters ()
    :effect (and (not (p)) (q) (when (p) (r)) (when (q) (not (r)))))
  ; forall over every item, with a nested when and a nested forall over boxes
  (:action mark-red
    :parameters ()
    :effect (forall (?x - item)
              (when (red ?x)
                (and (marked ?x)
                     (forall (?b - box) (when (not (= ?b ?x)) (inside ?x ?b)))))))
  ; forall over a type with no objects changes nothing
  (:action over-empty
    :parameters ()
    :effect (and (q) (forall (?x - ghost) (r))))
  ; negated condition in a when
  (:action unless-marked
    :parameters (?x - item)
    :effect (when (not (marked ?x)) (marked ?x))))
)";

const char* const effects_problem_text = R"(
(define (problem effects-1)
  (:domain effects)
  (:objects a b - item bx1 bx2 - box)
  (:init (p) (red a) (red bx1))
  (:goal (and)))
)";

Atoms after(const std::string& plan_text, const std::string& extra_init = "") {
  std::string problem = effects_problem_text;
  if (!extra_init.empty()) problem.replace(problem.find("(:init") + 6, 0, " " + extra_init);
  const testing::LoadedTask task = testing::load_task(effects_domain_text, problem);
  ValidationOptions options;
  options.keep_trace = true;
  const ValidationResult r = testing::validate_text(task, plan_text, options);
  EXPECT_TRUE(r.valid) << r.summary();
  return r.states.empty() ? Atoms{} : r.states.back().atoms;
}

TEST(EffectSemantics, AtomBothDeletedAndAddedStaysTrue) {
  EXPECT_EQ(after("(both)"), (Atoms{"(p)", "(red a)", "(red bx1)"}));
}

TEST(EffectSemantics, ConditionalDeleteLosesAgainstAnAdd) {
  EXPECT_EQ(after("(both-conditional)", "(q)"), (Atoms{"(p)", "(q)", "(red a)", "(red bx1)"}));
}

TEST(EffectSemantics, ConditionsAreEvaluatedBeforeTheAction) {
  // (p) held before: r is added although the action deletes p; (q) did not hold before: r is not deleted.
  EXPECT_EQ(after("(flip)"), (Atoms{"(q)", "(r)", "(red a)", "(red bx1)"}));
}

TEST(EffectSemantics, NestedForallAndWhen) {
  EXPECT_EQ(after("(mark-red)"), (Atoms{"(inside a bx1)", "(inside a bx2)", "(inside bx1 bx2)", "(marked a)",
                                        "(marked bx1)", "(p)", "(red a)", "(red bx1)"}));
}

TEST(EffectSemantics, ForallOverAnEmptyTypeDoesNothing) {
  EXPECT_EQ(after("(over-empty)"), (Atoms{"(p)", "(q)", "(red a)", "(red bx1)"}));
}

TEST(EffectSemantics, ConstantsAndSubtypesAreQuantifiedOver) {
  EXPECT_EQ(after("(mark-red)", "(red lid)"),
            (Atoms{"(inside a bx1)", "(inside a bx2)", "(inside bx1 bx2)", "(inside lid bx1)", "(inside lid bx2)",
                   "(marked a)", "(marked bx1)", "(marked lid)", "(p)", "(red a)", "(red bx1)", "(red lid)"}));
}

TEST(EffectSemantics, NegatedWhenCondition) {
  EXPECT_EQ(after("(unless-marked b)\n(unless-marked b)"), (Atoms{"(marked b)", "(p)", "(red a)", "(red bx1)"}));
}

}  // namespace
}  // namespace artiplan::plan
