// Requirements: declared versus used (warnings), unsupported requirements and constructs (errors).
#include <gtest/gtest.h>

#include "pddl_test_helpers.hpp"

namespace artiplan::pddl {
namespace {

using testing::expect_error_at;
using testing::expect_warning;
using testing::parse_domain_text;

TEST(PddlRequirements, UndeclaredConstructsAreWarnings) {
  const auto result = parse_domain_text(
      "(define (domain d) (:requirements :strips) (:types t) (:predicates (p ?x - t) (q))\n"
      " (:derived (q) (exists (?x - t) (p ?x)))\n"
      " (:action a :parameters (?x ?y - t) :precondition (and (not (p ?x)) (or (q) (= ?x ?y)) (forall (?z - t) (p ?z)))\n"
      "  :effect (and (forall (?z - t) (when (p ?z) (not (p ?z)))) (increase (total-cost) 1))))");
  ASSERT_TRUE(result.domain) << result.diagnostics.format();
  EXPECT_FALSE(result.diagnostics.has_errors());
  expect_warning(result.diagnostics, "uses ':types' but does not declare :typing");
  expect_warning(result.diagnostics, "uses 'not' but does not declare :negative-preconditions");
  expect_warning(result.diagnostics, "uses 'or' but does not declare :disjunctive-preconditions");
  expect_warning(result.diagnostics, "uses '=' but does not declare :equality");
  expect_warning(result.diagnostics, "uses 'exists' but does not declare :existential-preconditions");
  expect_warning(result.diagnostics, "uses 'forall' but does not declare :universal-preconditions");
  expect_warning(result.diagnostics, "uses 'forall' but does not declare :conditional-effects");
  expect_warning(result.diagnostics, "uses ':derived' but does not declare :derived-predicates");
  expect_warning(result.diagnostics, "uses 'increase' but does not declare :action-costs");  // not ':functions'

  expect_warning(result.diagnostics, "(total-cost) is increased but not declared");
}

TEST(PddlRequirements, WhenWarningNamesTheConstruct) {
  const auto result = parse_domain_text(
      "(define (domain d) (:requirements :strips) (:predicates (p) (q))\n (:action a :effect (when (p) (q))))");
  const Diagnostic* warning = testing::find_diagnostic(result.diagnostics, Severity::warning, "uses 'when'");
  ASSERT_NE(warning, nullptr) << result.diagnostics.format();
  EXPECT_EQ(warning->message, "uses 'when' but does not declare :conditional-effects");
  EXPECT_EQ(warning->location.line, 2u);
  EXPECT_EQ(warning->location.column, 21u);
}

TEST(PddlRequirements, AdlAndQuantifiedCoverTheirParts) {
  const auto adl = parse_domain_text(
      "(define (domain d) (:requirements :adl) (:predicates (p ?x) (q))\n"
      " (:action a :parameters (?x) :precondition (or (not (p ?x)) (exists (?y) (p ?y)) (= ?x ?x))"
      " :effect (forall (?y) (when (p ?y) (q)))))");
  ASSERT_TRUE(adl.domain) << adl.diagnostics.format();
  EXPECT_TRUE(adl.diagnostics.all().empty()) << adl.diagnostics.format();
  const auto quantified = parse_domain_text(
      "(define (domain d) (:requirements :strips :quantified-preconditions) (:predicates (p ?x) (q))\n"
      " (:action a :precondition (and (exists (?y) (p ?y)) (forall (?y) (p ?y))) :effect (q)))");
  EXPECT_TRUE(quantified.diagnostics.all().empty()) << quantified.diagnostics.format();
}

TEST(PddlRequirements, MissingRequirementsSectionIsAWarning) {
  const auto result = parse_domain_text("(define (domain d) (:predicates (p)) (:action a :effect (p)))");
  ASSERT_TRUE(result.domain);
  expect_warning(result.diagnostics, "no :requirements section");
}

TEST(PddlRequirements, UnknownAndUnsupportedRequirements) {
  const auto result = parse_domain_text(
      "(define (domain d)\n (:requirements :strips :durative-actions :magic :preferences)\n (:predicates (p)))");
  EXPECT_FALSE(result.domain);
  expect_error_at(result.diagnostics, "requirement ':durative-actions' is not supported", 2, 25);
  expect_error_at(result.diagnostics, "unknown requirement ':magic'", 2, 43);
  expect_error_at(result.diagnostics, "requirement ':preferences' is not supported", 2, 50);
}

TEST(PddlRequirements, NumericFluentsRequirementToleratedForCosts) {
  const auto result = parse_domain_text(
      "(define (domain d) (:requirements :strips :numeric-fluents) (:predicates (p))\n"
      " (:functions (total-cost) - number) (:action a :effect (and (p) (increase (total-cost) 2))))");
  ASSERT_TRUE(result.domain) << result.diagnostics.format();
  expect_warning(result.diagnostics, "accepted for action costs only");
}

struct UnsupportedCase {
  const char* name;
  std::string text;
  const char* message;
  std::uint32_t line;
  std::uint32_t column;
};

class PddlUnsupportedDomain : public ::testing::TestWithParam<UnsupportedCase> {};

TEST_P(PddlUnsupportedDomain, IsRefusedWithItsLocation) {
  const UnsupportedCase& c = GetParam();
  const auto result = parse_domain_text(c.text);
  EXPECT_FALSE(result.domain);
  expect_error_at(result.diagnostics, c.message, c.line, c.column);
}

const std::string kHead = "(define (domain d) (:requirements :strips) (:predicates (p ?x) (q))\n";

INSTANTIATE_TEST_SUITE_P(
    Constructs, PddlUnsupportedDomain,
    ::testing::Values(
        UnsupportedCase{"DurativeAction", kHead + " (:durative-action a :parameters () :duration (= ?duration 1)))",
                        "':durative-action' is not supported (:durative-actions)", 2, 3},
        UnsupportedCase{"NumericComparison", kHead + " (:action a :precondition (< (f) 3) :effect (q)))",
                        "the numeric comparison '<' is not supported", 2, 28},
        UnsupportedCase{"NumericEquality", kHead + " (:action a :precondition (= (f) 3) :effect (q)))",
                        "a numeric comparison '=' is not supported", 2, 28},
        UnsupportedCase{"Decrease", kHead + " (:action a :effect (decrease (total-cost) 1)))",
                        "the numeric effect 'decrease' is not supported", 2, 22},
        UnsupportedCase{"Assign", kHead + " (:action a :effect (and (q) (assign (fuel) 1))))",
                        "the numeric effect 'assign' is not supported", 2, 31},
        UnsupportedCase{"ScaleUp", kHead + " (:action a :effect (scale-up (fuel) 2)))",
                        "the numeric effect 'scale-up' is not supported", 2, 22},
        UnsupportedCase{"IncreaseOtherFluent", kHead + " (:action a :effect (increase (fuel) 2)))",
                        "increasing the fluent 'fuel' is not supported", 2, 32},
        UnsupportedCase{"ArithmeticCost", kHead + " (:action a :effect (increase (total-cost) (+ 1 2))))",
                        "the arithmetic operator '+' is not supported", 2, 45},
        UnsupportedCase{"ObjectFluentType", "(define (domain d)\n (:functions (loc) - place))",
                        "the function type 'place' is not supported (:object-fluents", 2, 22},
        UnsupportedCase{"FunctionTermArgument", kHead + " (:action a :precondition (p (f)) :effect (q)))",
                        "a function term as an argument is not supported", 2, 30},
        UnsupportedCase{"Preference", kHead + " (:action a :precondition (preference x (q)) :effect (q)))",
                        "'preference' is not supported", 2, 28},
        UnsupportedCase{"Constraints", kHead + " (:constraints (q)))", "the ':constraints' section is not supported",
                        2, 3},
        UnsupportedCase{"AtEnd", kHead + " (:action a :effect (at end (q))))", "'at end' is not supported", 2, 22}),
    [](const ::testing::TestParamInfo<UnsupportedCase>& info) { return std::string(info.param.name); });

TEST(PddlUnsupportedProblem, TimedLiteralsMetricsAndConstraints) {
  const Domain domain = load_domain_string(testing::kLogisticsDomain);
  struct Case {
    std::string text;
    const char* message;
    std::uint32_t line, column;
  };
  const std::string head = "(define (problem p) (:domain mini-logistics) (:objects t - truck)\n";
  const Case cases[] = {
      {head + " (:init (at 10 (at t depot))) (:goal (and)))", "the timed initial literal '(at 10 ...)' is not supported",
       2, 10},
      {head + " (:init) (:goal (and)) (:metric maximize (total-cost)))", "':metric maximize' is not supported", 2, 33},
      {head + " (:init) (:goal (and)) (:metric minimize (total-time)))", "this metric is not supported", 2, 42},
      {head + " (:init) (:goal (and)) (:metric minimize (+ (total-cost) 1)))",
       "the arithmetic operator '+' is not supported", 2, 43},
      {head + " (:init) (:goal (and)) (:constraints (at t depot)))", "the ':constraints' section is not supported", 2,
       25},
  };
  for (const Case& c : cases) {
    Diagnostics diagnostics;
    EXPECT_FALSE(parse_problem(c.text, "problem.pddl", domain, diagnostics)) << c.text;
    expect_error_at(diagnostics, c.message, c.line, c.column);
  }
}

}  // namespace
}  // namespace artiplan::pddl
