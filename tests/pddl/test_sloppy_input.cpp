// Sloppy but unambiguous input, as real IPC files have it: accepted with a warning.
#include <gtest/gtest.h>

#include "artiplan/pddl/writer.hpp"
#include "pddl_test_helpers.hpp"

namespace artiplan::pddl {
namespace {

using testing::expect_warning;
using testing::parse_domain_text;

TEST(PddlSloppyInput, ObjectRepeatingAConstantIsDropped) {
  const Domain domain = load_domain_string(testing::kLogisticsDomain);
  Diagnostics diagnostics;
  const auto problem = parse_problem(
      "(define (problem p) (:domain mini-logistics) (:objects depot - location t - truck)"
      " (:init (at t depot)) (:goal (at t depot)))",
      "p.pddl", domain, diagnostics);
  ASSERT_TRUE(problem) << diagnostics.format();
  expect_warning(diagnostics, "object 'depot' is also a domain constant");
  ASSERT_EQ(problem->objects.size(), 1u);
  EXPECT_EQ(problem->objects[0].name, "t");
}

TEST(PddlSloppyInput, ObjectClashingWithAConstantIsAnError) {
  const Domain domain = load_domain_string(testing::kLogisticsDomain);
  Diagnostics diagnostics;
  EXPECT_FALSE(parse_problem("(define (problem p) (:domain mini-logistics) (:objects depot - truck) (:goal (and)))",
                             "p.pddl", domain, diagnostics));
  testing::expect_error_at(diagnostics, "clashes with the domain constant", 1, 56);
}

TEST(PddlSloppyInput, ParentTypeNotDeclaredIsDeclaredUnderObject) {
  const auto result = parse_domain_text(
      "(define (domain d) (:requirements :typing) (:types truck - vehicle) (:predicates (v ?x - vehicle)))");
  ASSERT_TRUE(result.domain) << result.diagnostics.format();
  expect_warning(result.diagnostics, "type 'vehicle' is used as a parent but not declared");
  ASSERT_EQ(result.domain->types.size(), 2u);
  EXPECT_EQ(result.domain->types[1].name, "vehicle");
  EXPECT_TRUE(result.domain->types[1].parents.empty());
}

TEST(PddlSloppyInput, TypesWithoutTypesSection) {
  const auto result = parse_domain_text(
      "(define (domain d) (:requirements :typing) (:predicates (at ?x - thing ?r - room))"
      " (:action a :parameters (?r - room) :effect (forall (?x - thing) (at ?x ?r))))");
  ASSERT_TRUE(result.domain) << result.diagnostics.format();
  expect_warning(result.diagnostics, "type 'thing' is used but the domain has no :types section");
  expect_warning(result.diagnostics, "type 'room' is used but the domain has no :types section");
  EXPECT_EQ(result.domain->types.size(), 2u);
}

TEST(PddlSloppyInput, ObjectTypeAndUntypedParametersInATypedDomain) {
  const auto result = parse_domain_text(
      "(define (domain d) (:requirements :typing) (:types ball)\n"
      " (:predicates (held ?x - object) (round ?b - ball))\n"
      " (:action a :parameters (?x ?b - ball) :precondition (and (round ?x) (held ?b)) :effect (held ?x)))");
  ASSERT_TRUE(result.domain) << result.diagnostics.format();
  EXPECT_FALSE(result.diagnostics.has_errors());
}

TEST(PddlSloppyInput, EmptyPreconditionsAndEffects) {
  const auto result = parse_domain_text(
      "(define (domain d) (:requirements :strips) (:predicates (p))\n"
      " (:action a :precondition () :effect (p))\n (:action b :precondition (and) :effect ())\n"
      " (:action c :effect (and (p))))");
  ASSERT_TRUE(result.domain) << result.diagnostics.format();
  EXPECT_TRUE(result.diagnostics.all().empty()) << result.diagnostics.format();
  EXPECT_TRUE(result.domain->actions[0].precondition.children.empty());
  EXPECT_TRUE(result.domain->actions[2].precondition.children.empty());
}

TEST(PddlSloppyInput, RepeatedNameInPredicateDeclaration) {
  // logistics00 declares (in ?obj ?obj): only the arity matters there.
  const auto result = parse_domain_text("(define (domain d) (:requirements :strips) (:predicates (in ?obj ?obj)))");
  ASSERT_TRUE(result.domain) << result.diagnostics.format();
  expect_warning(result.diagnostics, "duplicate parameter '?obj'");
  EXPECT_EQ(result.domain->predicates[0].parameters.size(), 2u);
}

TEST(PddlSloppyInput, DerivedPredicateNotDeclared) {
  const auto result = parse_domain_text(
      "(define (domain d) (:requirements :derived-predicates) (:predicates (p ?x))\n"
      " (:derived (dp ?x) (p ?x)))");
  ASSERT_TRUE(result.domain) << result.diagnostics.format();
  expect_warning(result.diagnostics, "derived predicate 'dp' is not declared");
  EXPECT_EQ(result.domain->predicates.size(), 2u);
}

TEST(PddlSloppyInput, NegativeInitFactAndMissingDomainSection) {
  const Domain domain = load_domain_string(testing::kLogisticsDomain);
  Diagnostics diagnostics;
  const auto problem =
      parse_problem("(define (problem p) (:objects t - truck) (:init (not (at t depot)) (at t depot)) (:goal (and)))",
                    "p.pddl", domain, diagnostics);
  ASSERT_TRUE(problem) << diagnostics.format();
  expect_warning(diagnostics, "negative fact in :init ignored");
  expect_warning(diagnostics, "no (:domain ...) section");
  EXPECT_EQ(problem->init.size(), 1u);
}

TEST(PddlSloppyInput, RequirementsMayBeDeclaredInTheProblem) {
  const Domain domain = load_domain_string(
      "(define (domain d) (:requirements :strips) (:predicates (p ?x)) (:action a :parameters (?x) :effect (p ?x)))");
  Diagnostics with, without;
  ASSERT_TRUE(
      parse_problem("(define (problem q) (:domain d) (:requirements :negative-preconditions) (:objects o)"
                    " (:goal (not (p o))))",
                    "q.pddl", domain, with));
  EXPECT_TRUE(with.all().empty()) << with.format();
  ASSERT_TRUE(
      parse_problem("(define (problem q) (:domain d) (:objects o) (:goal (not (p o))))", "q.pddl", domain, without));
  expect_warning(without, "uses 'not' but does not declare :negative-preconditions");
}

TEST(PddlSloppyInput, RepairedTokensGiveTheSameAstAsCleanText) {
  const auto glued = parse_domain_text(
      "(define (domain d) (:requirements :typing) (:types j l -thing)\n"
      " (:predicates (a?x ?y -j) (b ?x))\n (:action m :parameters (?x?y -j) :effect (a?x ?y)))");
  const auto clean = parse_domain_text(
      "(define (domain d) (:requirements :typing) (:types j l - thing)\n"
      " (:predicates (a ?x ?y - j) (b ?x))\n (:action m :parameters (?x ?y - j) :effect (a ?x ?y)))");
  ASSERT_TRUE(glued.domain) << glued.diagnostics.format();
  ASSERT_TRUE(clean.domain) << clean.diagnostics.format();
  EXPECT_EQ(*glued.domain, *clean.domain);
  // The clean text warns only that 'thing' is an undeclared parent; the glued one also for each repair.
  EXPECT_EQ(glued.diagnostics.all().size(), clean.diagnostics.all().size() + 6) << glued.diagnostics.format();
}

TEST(PddlSloppyInput, TypeWithSeveralParentsKeepsThemAllAndRoundTrips) {
  const auto result = parse_domain_text(
      "(define (domain d) (:requirements :typing) (:types place surface - object area - place area - surface)\n"
      " (:predicates (visited ?p - place) (covered ?s - surface))\n"
      " (:action cover :parameters (?s - surface) :precondition (visited ?s) :effect (covered ?s)))");
  ASSERT_TRUE(result.domain) << result.diagnostics.format();
  expect_warning(result.diagnostics, "type 'area' is declared again, under 'surface'");
  ASSERT_EQ(result.domain->types.size(), 3u);
  EXPECT_EQ(result.domain->types[2].parents, (std::vector<std::string>{"place", "surface"}));
  // (visited ?s) with ?s a surface is fine: area is below both place and surface.
  const auto again = parse_domain_text(write_domain(*result.domain));
  ASSERT_TRUE(again.domain) << again.diagnostics.format();
  EXPECT_EQ(*again.domain, *result.domain);
}

TEST(PddlSloppyInput, NegativeNumbersAndInnerHyphensAreNotSplit) {
  const Domain domain = load_domain_string(testing::kLogisticsDomain);
  Diagnostics diagnostics;
  EXPECT_FALSE(
      parse_problem("(define (problem p) (:domain mini-logistics) (:objects a-b - location)\n"
                    " (:init (= (distance a-b a-b) -3)) (:goal (and)))",
                    "p.pddl", domain, diagnostics));
  testing::expect_error_at(diagnostics, "action costs must not be negative", 2, 9);
  EXPECT_EQ(diagnostics.all().size(), 1u) << diagnostics.format();
}

TEST(PddlSloppyInput, ManyRepairsAreCountedAfterTheFirstTwenty) {
  std::string predicates;
  for (int i = 0; i < 25; ++i) predicates += " (p" + std::to_string(i) + " ?x -object)";
  const auto result =
      parse_domain_text("(define (domain d) (:requirements :typing)\n (:predicates" + predicates + "))");
  ASSERT_TRUE(result.domain) << result.diagnostics.format();
  ASSERT_EQ(result.diagnostics.all().size(), 21u) << result.diagnostics.format();
  EXPECT_NE(result.diagnostics.all().back().message.find("5 more repaired tokens"), std::string::npos);
  EXPECT_EQ(result.diagnostics.all().back().location.line, 2u);
}

}  // namespace
}  // namespace artiplan::pddl
