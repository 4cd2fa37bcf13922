// Every supported construct parses into the AST it means.
#include <gtest/gtest.h>

#include "pddl_test_helpers.hpp"

namespace artiplan::pddl {
namespace {

using testing::parse_domain_text;

constexpr std::string_view kFullDomain = R"(
; A domain that uses every supported construct once.
(define (domain Everything)
  (:requirements :strips :typing :negative-preconditions :equality :disjunctive-preconditions
                 :existential-preconditions :universal-preconditions :conditional-effects
                 :derived-predicates :action-costs)
  (:types box ball - item  item room - object  crate)
  (:constants hall - room red-ball - ball)
  (:predicates (at ?i - item ?r - room) (open ?r - room) (holding ?i - (either box ball))
               (near ?a ?b - room) (reachable ?a ?b - room) (free))
  (:functions (total-cost) - number (weight ?i - item) - number)
  (:derived (reachable ?a ?b - room) (or (near ?a ?b) (exists (?c - room) (and (near ?a ?c) (reachable ?c ?b)))))
  (:action Move-All
    :parameters (?from ?to - room)
    :precondition (and (open ?to) (not (= ?from ?to)) (reachable ?from ?to)
                       (imply (open ?from) (free))
                       (forall (?i - item) (not (holding ?i))))
    :effect (and (forall (?i - item) (when (at ?i ?from) (and (at ?i ?to) (not (at ?i ?from)))))
                 (increase (total-cost) 3)))
  (:action pick
    :parameters (?i - item ?r - room)
    :precondition (and (at ?i ?r) (free))
    :effect (and (holding ?i) (not (free)) (increase (total-cost) (weight ?i))))
  (:action noop :parameters () :precondition () :effect (and)))
)";

TEST(PddlConstructs, DomainHeaderRequirementsAndTypes) {
  const auto result = parse_domain_text(kFullDomain);
  ASSERT_TRUE(result.domain) << result.diagnostics.format();
  const Domain& domain = *result.domain;
  EXPECT_EQ(domain.name, "everything");  // names are lower-cased
  ASSERT_EQ(domain.requirements.size(), 10u);
  EXPECT_EQ(domain.requirements[0].text, ":strips");
  EXPECT_EQ(domain.requirements[0].location.line, 4u);
  ASSERT_EQ(domain.types.size(), 5u);
  EXPECT_EQ(domain.types[0].name, "box");
  EXPECT_EQ(domain.types[0].parents, std::vector<std::string>{"item"});
  EXPECT_EQ(domain.types[3].name, "room");
  EXPECT_EQ(domain.types[3].parents, std::vector<std::string>{"object"});
  EXPECT_EQ(domain.types[4].name, "crate");
  EXPECT_TRUE(domain.types[4].parents.empty());  // untyped tail of the list: under object
  ASSERT_EQ(domain.constants.size(), 2u);
  EXPECT_EQ(domain.constants[1].name, "red-ball");
  EXPECT_EQ(domain.constants[1].types, std::vector<std::string>{"ball"});
}

TEST(PddlConstructs, PredicatesFunctionsAndEither) {
  const auto result = parse_domain_text(kFullDomain);
  ASSERT_TRUE(result.domain) << result.diagnostics.format();
  const Domain& domain = *result.domain;
  ASSERT_EQ(domain.predicates.size(), 6u);
  EXPECT_EQ(domain.predicates[2].name, "holding");
  EXPECT_EQ(domain.predicates[2].parameters[0].types, (std::vector<std::string>{"box", "ball"}));
  EXPECT_EQ(domain.predicates[3].parameters.size(), 2u);
  EXPECT_EQ(domain.predicates[3].parameters[0].types, std::vector<std::string>{"room"});
  EXPECT_TRUE(domain.predicates[5].parameters.empty());
  ASSERT_EQ(domain.functions.size(), 2u);
  EXPECT_EQ(domain.functions[0].name, "total-cost");
  EXPECT_EQ(domain.functions[1].parameters.size(), 1u);
  EXPECT_EQ(domain.functions[1].type, "number");
}

TEST(PddlConstructs, DerivedPredicate) {
  const auto result = parse_domain_text(kFullDomain);
  ASSERT_TRUE(result.domain) << result.diagnostics.format();
  ASSERT_EQ(result.domain->derived_predicates.size(), 1u);
  const DerivedPredicate& derived = result.domain->derived_predicates[0];
  EXPECT_EQ(derived.predicate, "reachable");
  EXPECT_EQ(derived.parameters.size(), 2u);
  EXPECT_EQ(derived.body.kind, Condition::Kind::disjunction);
  ASSERT_EQ(derived.body.children.size(), 2u);
  const Condition& exists = derived.body.children[1];
  EXPECT_EQ(exists.kind, Condition::Kind::exists);
  ASSERT_EQ(exists.variables.size(), 1u);
  EXPECT_EQ(exists.variables[0].name, "?c");
  EXPECT_EQ(exists.children[0].kind, Condition::Kind::conjunction);
}

TEST(PddlConstructs, PreconditionOperators) {
  const auto result = parse_domain_text(kFullDomain);
  ASSERT_TRUE(result.domain) << result.diagnostics.format();
  const Action& move = result.domain->actions[0];
  EXPECT_EQ(move.name, "move-all");
  ASSERT_EQ(move.parameters.size(), 2u);
  EXPECT_EQ(move.parameters[1].name, "?to");
  EXPECT_EQ(move.parameters[1].types, std::vector<std::string>{"room"});
  const Condition& pre = move.precondition;
  ASSERT_EQ(pre.kind, Condition::Kind::conjunction);
  ASSERT_EQ(pre.children.size(), 5u);
  EXPECT_EQ(pre.children[0].kind, Condition::Kind::atom);
  EXPECT_EQ(pre.children[0].atom.predicate, "open");
  EXPECT_EQ(pre.children[0].atom.arguments[0].name, "?to");
  EXPECT_TRUE(pre.children[0].atom.arguments[0].is_variable());
  EXPECT_EQ(pre.children[1].kind, Condition::Kind::negation);
  EXPECT_EQ(pre.children[1].children[0].atom.predicate, "=");
  EXPECT_EQ(pre.children[3].kind, Condition::Kind::implication);
  EXPECT_EQ(pre.children[3].children.size(), 2u);
  EXPECT_EQ(pre.children[4].kind, Condition::Kind::forall);
  EXPECT_EQ(pre.children[4].variables[0].types, std::vector<std::string>{"item"});
}

TEST(PddlConstructs, EffectsForallWhenIncrease) {
  const auto result = parse_domain_text(kFullDomain);
  ASSERT_TRUE(result.domain) << result.diagnostics.format();
  const Effect& effect = result.domain->actions[0].effect;
  ASSERT_EQ(effect.kind, Effect::Kind::conjunction);
  ASSERT_EQ(effect.children.size(), 2u);
  const Effect& forall = effect.children[0];
  EXPECT_EQ(forall.kind, Effect::Kind::forall);
  ASSERT_EQ(forall.children.size(), 1u);
  const Effect& when = forall.children[0];
  EXPECT_EQ(when.kind, Effect::Kind::when);
  ASSERT_TRUE(when.condition);
  EXPECT_EQ(when.condition->atom.predicate, "at");
  EXPECT_EQ(when.children[0].children[1].kind, Effect::Kind::del);
  EXPECT_EQ(when.children[0].children[1].atom.predicate, "at");
  const Effect& cost = effect.children[1];
  EXPECT_EQ(cost.kind, Effect::Kind::increase);
  EXPECT_EQ(cost.atom.predicate, "total-cost");
  ASSERT_TRUE(cost.value);
  EXPECT_EQ(cost.value->kind, NumericExpression::Kind::number);
  EXPECT_EQ(cost.value->number, 3);
  const Effect& weighted = result.domain->actions[1].effect.children[2];
  ASSERT_TRUE(weighted.value);
  EXPECT_EQ(weighted.value->kind, NumericExpression::Kind::function);
  EXPECT_EQ(weighted.value->function.predicate, "weight");
  EXPECT_EQ(weighted.value->function.arguments[0].name, "?i");
}

TEST(PddlConstructs, EmptyPreconditionAndEffect) {
  const auto result = parse_domain_text(kFullDomain);
  ASSERT_TRUE(result.domain) << result.diagnostics.format();
  const Action& noop = result.domain->actions[2];
  EXPECT_TRUE(noop.parameters.empty());
  EXPECT_EQ(noop.precondition.kind, Condition::Kind::conjunction);
  EXPECT_TRUE(noop.precondition.children.empty());
  EXPECT_EQ(noop.effect.kind, Effect::Kind::conjunction);
  EXPECT_TRUE(noop.effect.children.empty());
}

TEST(PddlConstructs, FullDomainHasNoWarnings) {
  const auto result = parse_domain_text(kFullDomain);
  ASSERT_TRUE(result.domain);
  EXPECT_TRUE(result.diagnostics.all().empty()) << result.diagnostics.format();
}

TEST(PddlConstructs, LocationsPointAtTheText) {
  const auto result = parse_domain_text("(define (domain d)\n  (:predicates (p ?x))\n  (:action a\n    :parameters (?x)\n"
                                        "    :precondition (p ?x)\n    :effect (not (p ?x))))");
  ASSERT_TRUE(result.domain) << result.diagnostics.format();
  const Action& action = result.domain->actions[0];
  EXPECT_EQ(action.location.line, 3u);
  EXPECT_EQ(action.location.column, 3u);
  EXPECT_EQ(action.precondition.atom.location.line, 5u);
  EXPECT_EQ(action.precondition.atom.arguments[0].location.column, 22u);
  EXPECT_EQ(action.effect.location.line, 6u);
  EXPECT_EQ(action.effect.location.column, 13u);
  EXPECT_EQ(action.location.str(), "domain.pddl:3:3");
}

TEST(PddlConstructs, ProblemSections) {
  Diagnostics diagnostics;
  const Domain domain = load_domain_string(testing::kLogisticsDomain);
  const auto problem = parse_problem(R"(
(define (problem P1) (:domain MINI-LOGISTICS) (:requirements :adl)
  (:objects t1 - truck p1 p2 - package home - location)
  (:init (at t1 depot) (at p1 home) (at p2 depot) (road depot home) (road home depot)
         (= (total-cost) 0) (= (distance depot home) 4) (= (distance home depot) 2.5))
  (:goal (and (at t1 home) (not (at p1 depot)) (exists (?t - truck) (at ?t depot))))
  (:metric minimize (total-cost)))
)",
                                     "p1.pddl", domain, diagnostics);
  ASSERT_TRUE(problem) << diagnostics.format();
  EXPECT_TRUE(diagnostics.all().empty()) << diagnostics.format();
  EXPECT_EQ(problem->name, "p1");
  EXPECT_EQ(problem->domain_name, "mini-logistics");
  ASSERT_EQ(problem->objects.size(), 4u);
  EXPECT_EQ(problem->objects[2].types, std::vector<std::string>{"package"});
  ASSERT_EQ(problem->init.size(), 5u);
  EXPECT_EQ(problem->init[0].predicate, "at");
  EXPECT_EQ(problem->init[0].arguments[1].name, "depot");  // a domain constant
  ASSERT_EQ(problem->numeric_init.size(), 3u);
  EXPECT_EQ(problem->numeric_init[1].function.predicate, "distance");
  EXPECT_EQ(problem->numeric_init[1].value, 4);
  EXPECT_EQ(problem->numeric_init[2].value, 2.5);
  EXPECT_EQ(problem->goal.kind, Condition::Kind::conjunction);
  EXPECT_EQ(problem->goal.children[2].kind, Condition::Kind::exists);
  ASSERT_TRUE(problem->metric);
  EXPECT_TRUE(problem->metric->minimize);
  EXPECT_EQ(problem->metric->expression.function.predicate, "total-cost");
}

TEST(PddlConstructs, UntypedDomainAndProblem) {
  const Domain domain = load_domain_string(R"((define (domain g) (:requirements :strips)
    (:predicates (room ?r) (at ?b ?r))
    (:action move :parameters (?b ?from ?to)
      :precondition (and (room ?from) (room ?to) (at ?b ?from))
      :effect (and (at ?b ?to) (not (at ?b ?from))))))");
  Diagnostics diagnostics;
  const auto problem = parse_problem("(define (problem q) (:domain g) (:objects a b ball)"
                                     " (:init (room a) (room b) (at ball a)) (:goal (at ball b)))",
                                     "q.pddl", domain, diagnostics);
  ASSERT_TRUE(problem) << diagnostics.format();
  EXPECT_TRUE(problem->objects[0].types.empty());
  EXPECT_EQ(problem->goal.kind, Condition::Kind::atom);
}

TEST(PddlConstructs, CaseInsensitiveAndComments) {
  const auto result = parse_domain_text(
      "; leading comment\n(DEFINE (DOMAIN Mixed) ; trailing\n (:REQUIREMENTS :STRIPS)\n"
      " (:Predicates (On ?X ?Y)) ; (:action ignored\n"
      " (:ACTION Stack :Parameters (?A ?B) :Precondition (ON ?a ?b) :Effect (NOT (on ?A ?B))))");
  ASSERT_TRUE(result.domain) << result.diagnostics.format();
  EXPECT_EQ(result.domain->name, "mixed");
  EXPECT_EQ(result.domain->predicates[0].name, "on");
  EXPECT_EQ(result.domain->actions.size(), 1u);
  EXPECT_EQ(result.domain->actions[0].precondition.atom.arguments[0].name, "?a");
}

TEST(PddlConstructs, ArticulatedModelsParse) {
  for (const char* name : {"basic", "conditional"}) {
    const std::string directory = std::string(ARTIPLAN_SOURCE_DIR) + "/domains/articulated/";
    Diagnostics diagnostics;
    const auto domain = parse_domain_file(directory + name + "-domain.pddl", diagnostics);
    ASSERT_TRUE(domain) << diagnostics.format();
    EXPECT_EQ(domain->actions.size(), 2u) << name;
    const auto problem = parse_problem_file(directory + name + "-3joints-90.pddl", *domain, diagnostics);
    ASSERT_TRUE(problem) << diagnostics.format();
    EXPECT_FALSE(diagnostics.has_errors());
  }
}

TEST(PddlConstructs, LoadFunctionsThrowWithDiagnostics) {
  try {
    (void)load_domain_string("(define (domain d) (:predicates (p)) (:action a :effect (q)))", "bad.pddl");
    FAIL() << "expected PddlError";
  } catch (const PddlError& error) {
    EXPECT_TRUE(error.diagnostics().has_errors());
    EXPECT_NE(std::string(error.what()).find("bad.pddl:1:"), std::string::npos) << error.what();
  }
  Diagnostics diagnostics;
  EXPECT_FALSE(parse_domain_file("/nonexistent/domain.pddl", diagnostics));
  testing::expect_error_at(diagnostics, "cannot open", 0, 0);
}

}  // namespace
}  // namespace artiplan::pddl
