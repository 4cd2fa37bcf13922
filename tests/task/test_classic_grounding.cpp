// Small classic domains, written inline, with task sizes counted by hand.

#include <gtest/gtest.h>

#include <set>

#include "grounding_helpers.hpp"

using namespace artiplan;
using artiplan::testing::count_operators;
using artiplan::testing::find_fact;
using artiplan::testing::find_operator;
using artiplan::testing::ground_text;

namespace {

constexpr std::string_view gripper_domain = R"(
(define (domain gripper)
  (:requirements :strips :typing)
  (:types room ball gripper)
  (:predicates (at-robby ?r - room) (at ?b - ball ?r - room) (free ?g - gripper) (carry ?b - ball ?g - gripper))
  (:action move :parameters (?from ?to - room)
    :precondition (at-robby ?from)
    :effect (and (at-robby ?to) (not (at-robby ?from))))
  (:action pick :parameters (?b - ball ?r - room ?g - gripper)
    :precondition (and (at ?b ?r) (at-robby ?r) (free ?g))
    :effect (and (carry ?b ?g) (not (at ?b ?r)) (not (free ?g))))
  (:action drop :parameters (?b - ball ?r - room ?g - gripper)
    :precondition (and (carry ?b ?g) (at-robby ?r))
    :effect (and (at ?b ?r) (free ?g) (not (carry ?b ?g)))))
)";

constexpr std::string_view gripper_problem = R"(
(define (problem gripper-2)
  (:domain gripper)
  (:objects rooma roomb - room b1 b2 - ball left right - gripper)
  (:init (at-robby rooma) (at b1 rooma) (at b2 rooma) (free left) (free right))
  (:goal (and (at b1 roomb) (at b2 roomb))))
)";

TEST(ClassicGrounding, GripperSizes) {
  task::GroundingStatistics stats;
  const task::Task t = ground_text(gripper_domain, gripper_problem, {}, &stats);
  // at-robby 2 + at 4 + free 2 + carry 4
  EXPECT_EQ(t.num_facts(), 12U);
  // move: 2 (move rooma rooma adds and deletes the same atom: a no-op, dropped); pick 8; drop 8
  EXPECT_EQ(count_operators(t, "move"), 2U);
  EXPECT_EQ(count_operators(t, "pick"), 8U);
  EXPECT_EQ(count_operators(t, "drop"), 8U);
  EXPECT_EQ(stats.pruned_operators, 2U);
  EXPECT_FALSE(find_operator(t, "(move rooma rooma)").has_value());
  EXPECT_EQ(t.goal().size(), 2U);
  EXPECT_EQ(t.initial_facts().size(), 5U);
}

TEST(ClassicGrounding, GripperMutexGroups) {
  const task::Task t = ground_text(gripper_domain, gripper_problem);
  // robby's room (2 values), each ball: in a room or in a gripper (4 values); free stays binary because
  // its group {free g, carry b1 g, carry b2 g} loses the carry facts to the bigger ball groups.
  std::multiset<std::uint32_t> sizes;
  for (const task::Variable& v : t.variables()) sizes.insert(v.domain_size());
  EXPECT_EQ(sizes, (std::multiset<std::uint32_t>{2, 2, 2, 4, 4}));
  const task::FactId robby = *find_fact(t, "(at-robby rooma)");
  const task::Variable& v = t.variable(t.fact(robby).variable);
  EXPECT_EQ(v.facts.size(), 2U);
  EXPECT_FALSE(v.has_none_value);
  const task::FactId ball = *find_fact(t, "(at b1 rooma)");
  const task::Variable& b = t.variable(t.fact(ball).variable);
  EXPECT_EQ(b.facts.size(), 4U);
  EXPECT_FALSE(b.has_none_value);
  EXPECT_TRUE(std::count(b.facts.begin(), b.facts.end(), *find_fact(t, "(carry b1 left)")) == 1);
}

constexpr std::string_view types_domain = R"(
(define (domain fleet)
  (:requirements :strips :typing)
  (:types vehicle place - object truck car - vehicle)
  (:predicates (at ?v - vehicle ?p - place) (road ?a ?b - place) (marked ?x - object))
  (:action drive :parameters (?v - vehicle ?a ?b - place)
    :precondition (and (at ?v ?a) (road ?a ?b))
    :effect (and (at ?v ?b) (not (at ?v ?a))))
  (:action mark :parameters (?x - (either car place))
    :precondition ()
    :effect (marked ?x)))
)";

constexpr std::string_view types_problem = R"(
(define (problem fleet-1)
  (:domain fleet)
  (:objects t1 - truck c1 c2 - car p q r - place)
  (:init (at t1 p) (at c1 p) (at c2 q) (road p q) (road q r))
  (:goal (at t1 r)))
)";

TEST(ClassicGrounding, TypeHierarchyAndEither) {
  const task::Task t = ground_text(types_domain, types_problem);
  // drive: every vehicle (trucks and cars are vehicles) along reachable roads:
  // t1 p->q, q->r; c1 p->q, q->r; c2 q->r
  EXPECT_EQ(count_operators(t, "drive"), 5U);
  EXPECT_TRUE(find_operator(t, "(drive c2 q r)").has_value());
  EXPECT_FALSE(find_operator(t, "(drive c2 p q)").has_value());  // c2 never is at p
  // mark: cars and places, not the truck: 2 + 3
  EXPECT_EQ(count_operators(t, "mark"), 5U);
  EXPECT_FALSE(find_operator(t, "(mark t1)").has_value());
  // at: t1 at p,q,r; c1 at p,q,r; c2 at q,r = 8; marked: 5
  EXPECT_EQ(t.num_facts(), 13U);
  EXPECT_FALSE(find_fact(t, "(road p q)").has_value());
}

constexpr std::string_view quantified_domain = R"(
(define (domain lamps)
  (:requirements :adl)
  (:types lamp room)
  (:predicates (on ?l - lamp) (in ?l - lamp ?r - room) (dark ?r - room) (tidy ?r - room) (watched ?r - room))
  (:action switch-on :parameters (?l - lamp)
    :precondition (not (on ?l))
    :effect (on ?l))
  (:action close-room :parameters (?r - room)
    :precondition (forall (?l - lamp) (imply (in ?l ?r) (not (on ?l))))
    :effect (dark ?r))
  (:action tidy-up :parameters (?r - room)
    :precondition (exists (?l - lamp) (and (in ?l ?r) (on ?l)))
    :effect (tidy ?r))
  (:action watch :parameters (?r - room)
    :precondition (or (dark ?r) (tidy ?r))
    :effect (watched ?r)))
)";

constexpr std::string_view quantified_problem = R"(
(define (problem lamps-1)
  (:domain lamps)
  (:objects l1 l2 l3 - lamp kitchen hall - room)
  (:init (in l1 kitchen) (in l2 kitchen) (in l3 hall))
  (:goal (and (watched kitchen) (watched hall))))
)";

TEST(ClassicGrounding, UniversalPreconditionExpandedOverStaticFacts) {
  const task::Task t = ground_text(quantified_domain, quantified_problem);
  const task::OperatorView kitchen = t.op(*find_operator(t, "(close-room kitchen)"));
  // (imply (in l ?r) (not (on l))) for l1..l3: the static `in` leaves (not (on l1)) and (not (on l2)).
  // (The DNF copy that picks (not (on l3)) over (not (in l3 kitchen)) survives too, with a stronger
  // precondition; the first copy is the one that the static facts simplify.)
  ASSERT_EQ(kitchen.precondition.size(), 2U);
  for (const task::Literal& l : kitchen.precondition) {
    EXPECT_FALSE(l.positive);
    EXPECT_TRUE(t.fact(l.fact).name == "(on l1)" || t.fact(l.fact).name == "(on l2)");
  }
  EXPECT_EQ(t.op(*find_operator(t, "(close-room hall)")).precondition.size(), 1U);
  EXPECT_TRUE(t.has_negative_conditions());
}

TEST(ClassicGrounding, ExistentialPreconditionBecomesParameters) {
  const task::Task t = ground_text(quantified_domain, quantified_problem);
  // one operator per witness lamp: kitchen has l1 and l2, hall has l3; printed with the room only
  EXPECT_EQ(count_operators(t, "tidy-up"), 3U);
  for (std::size_t o = 0; o < t.num_operators(); ++o) {
    const task::OperatorView v = t.op(static_cast<task::OperatorId>(o));
    if (v.name == "tidy-up") {
      EXPECT_EQ(v.arguments.size(), 1U);
      ASSERT_EQ(v.precondition.size(), 1U);
      EXPECT_TRUE(t.fact(v.precondition[0].fact).name.starts_with("(on l"));
    }
  }
}

TEST(ClassicGrounding, SmallDisjunctionSplitIntoOperators) {
  const task::Task t = ground_text(quantified_domain, quantified_problem);
  // (or (dark ?r) (tidy ?r)): two copies per room, same printed name and arguments
  EXPECT_EQ(count_operators(t, "watch"), 4U);
  EXPECT_EQ(t.num_axioms(), 0U);
}

TEST(ClassicGrounding, BigDisjunctionCompiledIntoAxioms) {
  task::GroundingOptions options;
  options.max_disjunction_copies = 1;
  task::GroundingStatistics stats;
  const task::Task t = ground_text(quantified_domain, quantified_problem, options, &stats);
  // the three (imply (in l ?r) ...) of close-room and the (or (dark ?r) (tidy ?r)) of watch
  EXPECT_EQ(stats.compiled_disjunctions, 4U);
  EXPECT_EQ(count_operators(t, "watch"), 2U);
  const task::OperatorView w = t.op(*find_operator(t, "(watch hall)"));
  ASSERT_EQ(w.precondition.size(), 1U);
  const task::FactInfo& derived = t.fact(w.precondition[0].fact);
  EXPECT_TRUE(derived.derived);
  EXPECT_TRUE(derived.name.starts_with("(or-") && derived.name.ends_with(" hall)")) << derived.name;
  EXPECT_TRUE(t.variable(derived.variable).derived);
  // or-N(hall) <- (dark hall); or-N(hall) <- (tidy hall)
  std::set<std::string> bodies;
  for (std::size_t a = 0; a < t.num_axioms(); ++a) {
    const task::AxiomView v = t.axiom(static_cast<task::AxiomId>(a));
    if (v.head != w.precondition[0].fact) continue;
    ASSERT_EQ(v.body.size(), 1U);
    bodies.insert(t.fact(v.body[0].fact).name);
  }
  EXPECT_EQ(bodies, (std::set<std::string>{"(dark hall)", "(tidy hall)"}));
}

constexpr std::string_view conditional_domain = R"(
(define (domain paint)
  (:requirements :adl)
  (:types item)
  (:predicates (red ?i - item) (shiny ?i - item) (paintable ?i - item) (done))
  (:action paint-all :parameters ()
    :precondition ()
    :effect (and (done)
                 (forall (?i - item) (when (paintable ?i) (red ?i)))
                 (forall (?i - item) (when (red ?i) (shiny ?i))))))
)";

constexpr std::string_view conditional_problem = R"(
(define (problem paint-1)
  (:domain paint)
  (:objects a b c - item)
  (:init (paintable a) (paintable b))
  (:goal (done)))
)";

TEST(ClassicGrounding, StaticConditionsOfConditionalEffects) {
  const task::Task t = ground_text(conditional_domain, conditional_problem);
  ASSERT_EQ(t.num_operators(), 1U);
  const task::OperatorView o = t.op(0);
  // (paintable ?i) is static: true for a, b (the effect becomes unconditional), false for c (it vanishes)
  std::set<std::string> adds;
  for (task::FactId f : o.add) adds.insert(t.fact(f).name);
  EXPECT_EQ(adds, (std::set<std::string>{"(done)", "(red a)", "(red b)"}));
  // (when (red ?i) (shiny ?i)) stays conditional for a and b (red is fluent, judged before the operator);
  // (red c) is unreachable, so c's effect vanishes
  ASSERT_EQ(o.num_effects, 2U);
  for (std::uint32_t k = 0; k < o.num_effects; ++k) {
    const task::ConditionalEffectView e = t.effect(o.first_effect + k);
    ASSERT_EQ(e.condition.size(), 1U);
    EXPECT_TRUE(t.fact(e.condition[0].fact).name.starts_with("(red "));
    EXPECT_TRUE(t.fact(e.add[0]).name.starts_with("(shiny "));
  }
  EXPECT_EQ(t.num_facts(), 5U);
  EXPECT_FALSE(find_fact(t, "(red c)").has_value());
}

constexpr std::string_view derived_domain = R"(
(define (domain circuit)
  (:requirements :strips :typing :negative-preconditions :derived-predicates)
  (:types node)
  (:predicates (source ?n - node) (wire ?a ?b - node) (closed ?n - node) (powered ?n - node) (dark ?n - node)
               (checked ?n - node))
  (:derived (powered ?n - node) (and (source ?n) (closed ?n)))
  (:derived (powered ?n - node) (exists (?m - node) (and (powered ?m) (wire ?m ?n) (closed ?n))))
  (:derived (dark ?n - node) (not (powered ?n)))
  (:action close :parameters (?n - node) :precondition (not (closed ?n)) :effect (closed ?n))
  (:action check :parameters (?n - node) :precondition (dark ?n) :effect (checked ?n)))
)";

constexpr std::string_view derived_problem = R"(
(define (problem circuit-1)
  (:domain circuit)
  (:objects n1 n2 n3 - node)
  (:init (source n1) (wire n1 n2) (wire n2 n3))
  (:goal (and (powered n3) (checked n1))))
)";

TEST(ClassicGrounding, AxiomsAreStratified) {
  const task::Task t = ground_text(derived_domain, derived_problem);
  // powered n1 <- closed n1; powered n2 <- powered n1, closed n2; powered n3 <- powered n2, closed n3;
  // dark n <- not powered n (3)
  EXPECT_EQ(t.num_axioms(), 6U);
  EXPECT_EQ(t.num_axiom_layers(), 2U);
  for (std::size_t a = 0; a < t.num_axioms(); ++a) {
    const task::AxiomView v = t.axiom(static_cast<task::AxiomId>(a));
    const std::string& head = t.fact(v.head).name;
    EXPECT_TRUE(t.fact(v.head).derived);
    EXPECT_EQ(v.layer, head.starts_with("(dark") ? 1U : 0U) << head;
    for (const task::Literal& l : v.body)
      if (!l.positive) {
        EXPECT_TRUE(t.fact(l.fact).derived);
        EXPECT_LT(t.variable(t.fact(l.fact).variable).derived, 2);  // derived facts are variables too
      }
  }
  // 3 closed + 3 checked + 3 powered + 3 dark
  EXPECT_EQ(t.num_facts(), 12U);
  EXPECT_TRUE(t.has_axioms());
  for (task::FactId f : t.initial_facts()) EXPECT_FALSE(t.fact(f).derived);
}

TEST(ClassicGrounding, NonStratifiableAxiomsAreRefused) {
  constexpr std::string_view domain = R"(
(define (domain liar)
  (:requirements :strips :negative-preconditions :derived-predicates)
  (:predicates (p) (q) (s))
  (:derived (p) (and (s) (not (q))))
  (:derived (q) (p))
  (:derived (q) (not (p)))
  (:action a :parameters () :precondition () :effect (s)))
)";
  constexpr std::string_view problem = "(define (problem liar-1) (:domain liar) (:init) (:goal (p)))";
  try {
    (void)ground_text(domain, problem);
    FAIL() << "expected a PddlError";
  } catch (const pddl::PddlError& e) {
    EXPECT_NE(e.diagnostics().format().find("not stratifiable"), std::string::npos) << e.diagnostics().format();
    EXPECT_EQ(e.diagnostics().all().front().location.line, 5U);
  }
}

constexpr std::string_view cost_domain = R"(
(define (domain roads)
  (:requirements :strips :typing :action-costs)
  (:types place)
  (:predicates (at ?p - place) (road ?a ?b - place) (visited ?p - place))
  (:functions (length ?a ?b - place) - number (total-cost) - number)
  (:action drive :parameters (?a ?b - place)
    :precondition (and (at ?a) (road ?a ?b))
    :effect (and (at ?b) (not (at ?a)) (increase (total-cost) (length ?a ?b))))
  (:action honk :parameters (?a - place)
    :precondition (at ?a)
    :effect (and (visited ?a) (increase (total-cost) 2)))
  (:action wave :parameters (?a - place)
    :precondition (at ?a)
    :effect (visited ?a)))
)";

std::string cost_problem(bool metric) {
  return std::string(R"(
(define (problem roads-1)
  (:domain roads)
  (:objects x y z - place)
  (:init (at x) (road x y) (road y z) (= (length x y) 7) (= (length y z) 3) (= (total-cost) 0))
  (:goal (at z)))") + (metric ? "\n  (:metric minimize (total-cost))" : "") + ")";
}

TEST(ClassicGrounding, ActionCostsFromStaticFunctions) {
  const task::Task t = ground_text(cost_domain, cost_problem(true));
  EXPECT_TRUE(t.has_action_costs());
  EXPECT_EQ(t.op(*find_operator(t, "(drive x y)")).cost, 7);
  EXPECT_EQ(t.op(*find_operator(t, "(drive y z)")).cost, 3);
  EXPECT_EQ(t.op(*find_operator(t, "(honk x)")).cost, 2);
  EXPECT_EQ(t.op(*find_operator(t, "(wave x)")).cost, 0);  // no increase: free under the metric
}

TEST(ClassicGrounding, UnitCostsWithoutMetric) {
  const task::Task t = ground_text(cost_domain, cost_problem(false));
  EXPECT_FALSE(t.has_action_costs());
  for (std::size_t o = 0; o < t.num_operators(); ++o) EXPECT_EQ(t.op(static_cast<task::OperatorId>(o)).cost, 1);
}

TEST(ClassicGrounding, MissingCostValueIsALocatedError) {
  std::string problem = cost_problem(true);
  problem.replace(problem.find("(= (length y z) 3)"), 18, "");
  try {
    (void)ground_text(cost_domain, problem);
    FAIL() << "expected a PddlError";
  } catch (const pddl::PddlError& e) {
    const std::string text = e.diagnostics().format();
    EXPECT_NE(text.find("(length y z)"), std::string::npos) << text;
    EXPECT_EQ(e.diagnostics().all().front().location.line, 9U) << text;
  }
}

TEST(ClassicGrounding, ConditionalCostIsUnsupported) {
  std::string domain(cost_domain);
  domain.replace(domain.find("(increase (total-cost) 2)"), 25, "(when (at ?a) (increase (total-cost) 2))");
  domain.replace(domain.find(":requirements :strips"), 21, ":requirements :strips :conditional-effects");
  EXPECT_THROW((void)ground_text(domain, cost_problem(true)), task::UnsupportedError);
}

TEST(ClassicGrounding, UnreachableGoalGivesAnUnsolvableTask) {
  std::string problem = cost_problem(false);
  problem.replace(problem.find("(road y z)"), 10, "");
  const task::Task t = ground_text(cost_domain, problem);
  ASSERT_EQ(t.goal().size(), 1U);
  EXPECT_EQ(t.fact(t.goal()[0].fact).name, "(unreachable-goal)");
  for (std::size_t o = 0; o < t.num_operators(); ++o)
    for (task::FactId f : t.op(static_cast<task::OperatorId>(o)).add) EXPECT_NE(f, t.goal()[0].fact);
}

TEST(ClassicGrounding, EqualityIsEvaluatedAtGroundingTime) {
  constexpr std::string_view domain = R"(
(define (domain pairs)
  (:requirements :strips :equality :negative-preconditions)
  (:predicates (linked ?a ?b) (thing ?a))
  (:action link :parameters (?a ?b) :precondition (and (thing ?a) (thing ?b) (not (= ?a ?b)))
    :effect (linked ?a ?b)))
)";
  constexpr std::string_view problem =
      "(define (problem pairs-1) (:domain pairs) (:objects x y z) (:init (thing x) (thing y) (thing z))"
      " (:goal (linked x y)))";
  const task::Task t = ground_text(domain, problem);
  EXPECT_EQ(t.num_operators(), 6U);  // ordered pairs of distinct objects
  EXPECT_FALSE(find_operator(t, "(link x x)").has_value());
  for (std::size_t o = 0; o < t.num_operators(); ++o)
    EXPECT_TRUE(t.op(static_cast<task::OperatorId>(o)).precondition.empty());  // `thing` is static
}

}  // namespace
