// Every error class, with the exact line and column it is reported at.
#include <gtest/gtest.h>

#include "pddl_test_helpers.hpp"

namespace artiplan::pddl {
namespace {

using testing::expect_error_at;
using testing::parse_domain_text;

struct ProblemResult {
  std::optional<Problem> problem;
  Diagnostics diagnostics;
};

ProblemResult parse_problem_text(std::string_view text) {
  static const Domain domain = load_domain_string(testing::kLogisticsDomain);
  ProblemResult result;
  result.problem = parse_problem(text, "problem.pddl", domain, result.diagnostics);
  return result;
}

TEST(PddlErrors, UnclosedParenthesis) {
  const auto result = parse_domain_text("(define (domain d)\n  (:predicates (p ?x)\n  (:action a :effect (p ?x)))");
  EXPECT_FALSE(result.domain);
  expect_error_at(result.diagnostics, "'(' is never closed", 2, 3);
  expect_error_at(result.diagnostics, "the section ':action' at 3:3 starts inside this list", 2, 3);
}

TEST(PddlErrors, StrayClosingParenthesis) {
  const auto result = parse_domain_text("(define (domain d)\n  (:predicates (p)))\n)");
  EXPECT_FALSE(result.domain);
  expect_error_at(result.diagnostics, "')' without a matching '('", 3, 1);
}

TEST(PddlErrors, MissingParenthesisBeforeNextSection) {
  // The first action lacks its last ')', so the second one appears inside it.
  const auto result = parse_domain_text(
      "(define (domain d)\n  (:predicates (p))\n  (:action a :effect (p)\n  (:action b :effect (p)))");
  EXPECT_FALSE(result.domain);
  expect_error_at(result.diagnostics, "expected an action keyword", 4, 3);
}

TEST(PddlErrors, UnknownSection) {
  const auto result = parse_domain_text("(define (domain d)\n  (:predicates (p))\n  (:predicate (q)))");
  EXPECT_FALSE(result.domain);
  expect_error_at(result.diagnostics, "unknown domain section ':predicate'", 3, 4);
}

TEST(PddlErrors, UnknownActionKeyword) {
  const auto result =
      parse_domain_text("(define (domain d) (:predicates (p))\n (:action a :parameter () :effect (p)))");
  EXPECT_FALSE(result.domain);
  expect_error_at(result.diagnostics, "unknown action keyword ':parameter'", 2, 13);
}

TEST(PddlErrors, UnknownProblemSection) {
  const auto result = parse_problem_text("(define (problem p) (:domain mini-logistics)\n (:object t - truck))");
  EXPECT_FALSE(result.problem);
  expect_error_at(result.diagnostics, "unknown problem section ':object'", 2, 3);
}

TEST(PddlErrors, UnknownPredicate) {
  const auto result = parse_domain_text(
      "(define (domain d) (:predicates (p ?x))\n (:action a :parameters (?x)\n  :precondition (and (p ?x) (q ?x))\n"
      "  :effect (p ?x)))");
  EXPECT_FALSE(result.domain);
  expect_error_at(result.diagnostics, "unknown predicate 'q'", 3, 29);
}

TEST(PddlErrors, UnknownPredicateInEffectAndInit) {
  const auto domain = parse_domain_text("(define (domain d) (:predicates (p))\n (:action a :effect (and (p) (r))))");
  expect_error_at(domain.diagnostics, "unknown predicate 'r'", 2, 30);  // at the atom's '('

  const auto problem =
      parse_problem_text("(define (problem p) (:domain mini-logistics)\n (:init (parked)) (:goal (and)))");
  expect_error_at(problem.diagnostics, "unknown predicate 'parked'", 2, 9);
}

TEST(PddlErrors, UnknownFunction) {
  const auto result = parse_domain_text(
      "(define (domain d) (:requirements :action-costs) (:predicates (p)) (:functions (total-cost) - number)\n"
      " (:action a :effect (increase (total-cost) (fuel))))");
  expect_error_at(result.diagnostics, "unknown function 'fuel'", 2, 44);
}

TEST(PddlErrors, UnknownType) {
  const auto result = parse_domain_text(
      "(define (domain d) (:requirements :typing) (:types block)\n (:predicates (on ?x - block ?y - blok)))");
  EXPECT_FALSE(result.domain);
  expect_error_at(result.diagnostics, "unknown type 'blok'", 2, 30);
}

TEST(PddlErrors, UnknownTypeOfObject) {
  const auto result = parse_problem_text("(define (problem p) (:domain mini-logistics)\n (:objects t1 - lorry))");
  expect_error_at(result.diagnostics, "unknown type 'lorry'", 2, 12);
}

TEST(PddlErrors, WrongArity) {
  const auto result = parse_domain_text(
      "(define (domain d) (:predicates (on ?x ?y))\n (:action a :parameters (?x)\n  :precondition (on ?x)\n"
      "  :effect (on ?x ?x ?x)))");
  EXPECT_FALSE(result.domain);
  expect_error_at(result.diagnostics, "predicate 'on' takes 2 arguments, given 1", 3, 17);
  expect_error_at(result.diagnostics, "predicate 'on' takes 2 arguments, given 3", 4, 11);
}

TEST(PddlErrors, WrongArityInInitAndFunctions) {
  const auto result = parse_problem_text(
      "(define (problem p) (:domain mini-logistics) (:objects t - truck)\n (:init (at t)\n (= (distance depot) 3))"
      " (:goal (and)))");
  expect_error_at(result.diagnostics, "predicate 'at' takes 2 arguments, given 1", 2, 9);
  expect_error_at(result.diagnostics, "function 'distance' takes 2 arguments, given 1", 3, 5);
}

TEST(PddlErrors, UndefinedVariable) {
  const auto result = parse_domain_text(
      "(define (domain d) (:predicates (p ?x))\n (:action a :parameters (?x)\n  :precondition (p ?y)\n"
      "  :effect (forall (?z) (p ?w))))");
  EXPECT_FALSE(result.domain);
  expect_error_at(result.diagnostics, "undefined variable '?y'", 3, 20);
  expect_error_at(result.diagnostics, "undefined variable '?w'", 4, 27);
}

TEST(PddlErrors, QuantifiedVariableOutOfScope) {
  const auto result = parse_domain_text(
      "(define (domain d) (:requirements :adl) (:predicates (p ?x) (q))\n"
      " (:action a :precondition (and (exists (?v) (p ?v)) (p ?v)) :effect (q)))");
  expect_error_at(result.diagnostics, "undefined variable '?v'", 2, 56);
}

TEST(PddlErrors, UndefinedConstantAndObject) {
  const auto domain = parse_domain_text("(define (domain d) (:predicates (p ?x))\n (:action a :effect (p ghost)))");
  expect_error_at(domain.diagnostics, "undefined constant 'ghost'", 2, 24);
  const auto problem = parse_problem_text(
      "(define (problem p) (:domain mini-logistics) (:objects t - truck)\n (:init (at t depot))\n"
      " (:goal (at t nowhere)))");
  expect_error_at(problem.diagnostics, "undefined object 'nowhere'", 3, 15);
}

TEST(PddlErrors, DuplicateDefinitions) {
  const auto result = parse_domain_text(
      "(define (domain d) (:requirements :typing)\n (:types a b a)\n (:predicates (p) (p ?x))\n"
      " (:action act :parameters (?x ?x) :effect (p))\n (:action act :effect (p)))");
  EXPECT_FALSE(result.domain);
  testing::expect_warning(result.diagnostics, "type 'a' is declared twice");  // same parent: harmless
  expect_error_at(result.diagnostics, "duplicate predicate 'p'", 3, 19);
  expect_error_at(result.diagnostics, "duplicate parameter '?x'", 4, 31);
  expect_error_at(result.diagnostics, "duplicate action 'act'", 5, 2);
}

TEST(PddlErrors, DuplicateObjectsAndConstants) {
  const auto domain = parse_domain_text("(define (domain d) (:types t) (:constants c c - t c) (:predicates (p)))");
  testing::expect_warning(domain.diagnostics, "constant 'c' is declared twice");
  expect_error_at(domain.diagnostics, "duplicate constant 'c'", 1, 51);
  const auto problem =
      parse_problem_text("(define (problem p) (:domain mini-logistics)\n (:objects t1 t2 - truck t1 - package))");
  expect_error_at(problem.diagnostics, "duplicate object 't1' of type 'package'", 2, 26);
}

TEST(PddlErrors, TypeMismatchOfObject) {
  const auto result = parse_problem_text(
      "(define (problem p) (:domain mini-logistics) (:objects t1 - truck p1 - package)\n"
      " (:init (in t1 p1))\n (:goal (and)))");
  EXPECT_FALSE(result.problem);
  expect_error_at(result.diagnostics, "type mismatch: argument 1 of 'in' must be of type 'package'", 2, 13);
  expect_error_at(result.diagnostics, "argument 2 of 'in' must be of type 'truck', but 'p1' is of type 'package'", 2,
                  16);
}

TEST(PddlErrors, TypeMismatchOfConstantInDomain) {
  const auto result = parse_domain_text(
      "(define (domain d) (:requirements :typing) (:types room ball) (:constants hall - room)\n"
      " (:predicates (held ?b - ball))\n (:action a :effect (held hall)))");
  expect_error_at(result.diagnostics, "argument 1 of 'held' must be of type 'ball', but 'hall' is of type 'room'", 3,
                  27);
}

TEST(PddlErrors, TypeMismatchOfVariable) {
  const auto result = parse_domain_text(
      "(define (domain d) (:requirements :typing) (:types room ball)\n (:predicates (held ?b - ball))\n"
      " (:action a :parameters (?r - room) :effect (held ?r)))");
  expect_error_at(result.diagnostics, "argument 1 of 'held' must be of type 'ball', but '?r' is declared as 'room'", 3,
                  51);
}

TEST(PddlErrors, SubtypesAreNotMismatches) {
  const auto result = parse_domain_text(
      "(define (domain d) (:requirements :typing) (:types ball - thing thing)\n (:predicates (held ?b - thing))\n"
      " (:action a :parameters (?r - ball) :effect (held ?r))\n (:action b :parameters (?t - thing) :effect (held "
      "?t)))");
  EXPECT_TRUE(result.domain) << result.diagnostics.format();
}

TEST(PddlErrors, ProblemForAnotherDomain) {
  const auto result = parse_problem_text("(define (problem p)\n  (:domain blocksworld)\n  (:goal (and)))");
  EXPECT_FALSE(result.problem);
  expect_error_at(result.diagnostics,
                  "the problem is for domain 'blocksworld', but the domain given is 'mini-logistics'", 2, 12);
}

TEST(PddlErrors, DomainFileGivenAsProblem) {
  const auto result = parse_problem_text("(define (domain d))");
  expect_error_at(result.diagnostics, "expected 'problem', found 'domain' (this looks like a domain file)", 1, 10);
}

TEST(PddlErrors, SeveralErrorsAtOnce) {
  // One error in each of three actions: all three are reported.
  const auto result = parse_domain_text(
      "(define (domain d) (:predicates (p))\n (:action a :effect (q))\n (:action b :effect (p ?x))\n"
      " (:action c :bogus (p))\n (:action ok :effect (p)))");
  EXPECT_FALSE(result.domain);
  EXPECT_EQ(result.diagnostics.error_count(), 4u) << result.diagnostics.format();  // b: arity and ?x
  expect_error_at(result.diagnostics, "unknown predicate 'q'", 2, 21);
  expect_error_at(result.diagnostics, "undefined variable '?x'", 3, 24);
  expect_error_at(result.diagnostics, "unknown action keyword ':bogus'", 4, 13);
}

TEST(PddlErrors, RecoversAfterSyntaxErrorInSection) {
  const auto result = parse_domain_text("(define (domain d) (:predicates (p) x)\n (:action a :effect (q)))");
  EXPECT_EQ(result.diagnostics.error_count(), 2u) << result.diagnostics.format();
  expect_error_at(result.diagnostics, "expected '(' to start a predicate declaration", 1, 37);
  expect_error_at(result.diagnostics, "unknown predicate 'q'", 2, 21);
}

TEST(PddlErrors, DerivedPredicateInEffectOrInit) {
  const auto result = parse_domain_text(
      "(define (domain d) (:requirements :derived-predicates) (:predicates (p) (dp))\n"
      " (:derived (dp) (p))\n (:action a :effect (dp)))");
  expect_error_at(result.diagnostics, "derived predicate 'dp' cannot be changed by an effect", 3, 21);
}

TEST(PddlErrors, EmptyAndGarbageInput) {
  auto empty = parse_domain_text("");
  expect_error_at(empty.diagnostics, "empty input", 1, 1);
  auto comment_only = parse_domain_text("; nothing here\n");
  expect_error_at(comment_only.diagnostics, "empty input", 2, 1);
  auto not_define = parse_domain_text("(domain x)");
  expect_error_at(not_define.diagnostics, "expected 'define'", 1, 2);
  auto trailing = parse_domain_text("(define (domain d))\n(define (domain e))");
  expect_error_at(trailing.diagnostics, "after the end of the domain", 2, 1);
}

TEST(PddlErrors, DeepNestingIsAnErrorNotACrash) {
  std::string text = "(define (domain d) (:predicates (p)) (:action a :precondition ";
  for (int i = 0; i < 10000; ++i) text += "(not ";
  text += "(p)";
  for (int i = 0; i < 10000; ++i) text += ")";
  text += " :effect (p)))";
  const auto result = parse_domain_text(text);
  EXPECT_FALSE(result.domain);
  const Diagnostic* error = testing::find_diagnostic(result.diagnostics, Severity::error, "nested more than");
  ASSERT_NE(error, nullptr) << result.diagnostics.format();
  EXPECT_EQ(error->location.line, 1u);
}

TEST(PddlErrors, FormatShowsLineAndCaret) {
  const auto result =
      parse_domain_text("(define (domain d) (:requirements :strips) (:predicates (p))\n\t(:action a :effect (q)))");
  ASSERT_EQ(result.diagnostics.all().size(), 1u) << result.diagnostics.format();
  EXPECT_EQ(result.diagnostics.all()[0].format(),
            "domain.pddl:2:21: error: unknown predicate 'q'\n"
            "\t(:action a :effect (q)))\n"
            "\t                   ^\n");
}

}  // namespace
}  // namespace artiplan::pddl
