// Value maps: the grounder turns "shift" effects into value maps on the articulated encodings (ours, the
// authors', the two-sided one), the task they make is the task grounded effect by effect, and effects that
// are no shift (two fluent conditions, two targets for one source) stay conditional effects.

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <tuple>

#include "grounding_helpers.hpp"

using namespace artiplan;
using artiplan::testing::bundled;
using artiplan::testing::ground_files;
using artiplan::testing::ground_text;

namespace {

using Names = std::vector<std::string>;
using EffectByName = std::tuple<Names, Names, Names>;  // condition (with sign), adds, deletes
using OperatorByName = std::tuple<Names, Names, Names, std::set<EffectByName>>;

Names names(const task::Task& t, std::span<const task::FactId> facts) {
  Names out;
  for (task::FactId f : facts) out.push_back(t.fact(f).name);
  std::sort(out.begin(), out.end());
  return out;
}

Names names(const task::Task& t, std::span<const task::Literal> literals) {
  Names out;
  for (const task::Literal& l : literals) out.push_back((l.positive ? "" : "not ") + t.fact(l.fact).name);
  std::sort(out.begin(), out.end());
  return out;
}

/// The task by names, every conditional effect (expanded from value maps or not) listed with its operator.
std::map<std::string, OperatorByName> by_name(const task::Task& t) {
  std::map<std::string, OperatorByName> out;
  for (task::OperatorId o = 0; o < t.num_operators(); ++o) {
    const task::OperatorView op = t.op(o);
    std::set<EffectByName> effects;
    for (task::EffectId e = op.first_effect; e < op.first_effect + op.num_effects; ++e) {
      const task::ConditionalEffectView v = t.effect(e);
      EXPECT_EQ(v.owner, o);
      effects.insert({names(t, v.condition), names(t, v.add), names(t, v.del)});
    }
    out[t.operator_label(o)] = {names(t, op.precondition), names(t, op.add), names(t, op.del), std::move(effects)};
  }
  return out;
}

task::Task without_value_maps(const std::string& domain, const std::string& problem) {
  task::GroundingOptions options;
  options.value_maps = false;
  return ground_files(bundled(domain), bundled(problem), options);
}

void expect_same_task(const task::Task& with_maps, const task::Task& without_maps) {
  EXPECT_EQ(with_maps.num_facts(), without_maps.num_facts());
  EXPECT_EQ(with_maps.num_conditional_effects(), without_maps.num_conditional_effects());
  EXPECT_EQ(by_name(with_maps), by_name(without_maps));
}

/// Every value map is "angle += one step" on a joint's variable: each value moved, none kept.
void expect_rotation_maps(const task::Task& t) {
  for (task::OperatorId o = 0; o < t.num_operators(); ++o) {
    for (const task::ValueMapEffect& entry : t.op(o).value_maps) {
      const std::span<const std::uint32_t> to = t.value_map(entry.map);
      const task::Variable& variable = t.variable(entry.variable);
      ASSERT_EQ(to.size(), variable.domain_size());
      std::set<std::uint32_t> image(to.begin(), to.end());
      EXPECT_EQ(image.size(), to.size()) << "a rotation is a permutation of the angles";
      for (std::uint32_t a = 0; a < variable.facts.size(); ++a) EXPECT_NE(to[a], a);
    }
  }
}

struct Model {
  std::string domain, problem;
  bool angle_parameters = true;  ///< operators per start angle, which share their list of value maps
};

class ArticulatedValueMaps : public ::testing::TestWithParam<Model> {};

TEST_P(ArticulatedValueMaps, ShiftsBecomeValueMapsOfTheSameTask) {
  const Model& m = GetParam();
  const task::Task t = ground_files(bundled(m.domain), bundled(m.problem));
  EXPECT_GT(t.num_value_map_effects(), 0U);
  EXPECT_EQ(t.num_explicit_effects(), 0U) << "every conditional effect of the encoding is a shift";
  EXPECT_GT(t.num_conditional_effects(), 0U);
  // Operators that turn the same joints the same way share one stored list, and the tables are few.
  if (m.angle_parameters) {
    EXPECT_LT(t.num_stored_value_map_effects(), t.num_value_map_effects());
  }
  EXPECT_LE(t.num_value_maps(), 2U);  // one step up, one step down
  expect_rotation_maps(t);
  expect_same_task(t, without_value_maps(m.domain, m.problem));
}

INSTANTIATE_TEST_SUITE_P(
    Encodings, ArticulatedValueMaps,
    ::testing::Values(Model{"articulated/conditional-domain.pddl", "articulated/conditional-3joints-90.pddl"},
                      Model{"articulated/authors-conditional-domain.pddl",
                            "articulated/authors-conditional-3links-45.pddl"},
                      Model{"articulated/two-sided-domain.pddl", "articulated/two-sided-3joints-90.pddl", false}));

TEST(ValueMaps, OffByOption) {
  const task::Task t =
      without_value_maps("articulated/conditional-domain.pddl", "articulated/conditional-3joints-90.pddl");
  EXPECT_EQ(t.num_value_map_effects(), 0U);
  EXPECT_EQ(t.num_explicit_effects(), t.num_conditional_effects());
}

// A counter that moves up a chain of levels, in names that mean nothing to the grounder.
constexpr std::string_view kChainDomain = R"(
(define (domain chain)
  (:requirements :strips :conditional-effects)
  (:predicates (at ?c ?v) (next ?a ?b) (on ?c) (lit ?c) (ready))
  (:action step
    :parameters ()
    :precondition (ready)
    :effect (forall (?c ?a ?b)
      (when (and (on ?c) (at ?c ?a) (next ?a ?b))
        (and (not (at ?c ?a)) (at ?c ?b)))))
  (:action step-if-lit
    :parameters ()
    :precondition (ready)
    :effect (forall (?c ?a ?b)
      (when (and (lit ?c) (at ?c ?a) (next ?a ?b))
        (and (not (at ?c ?a)) (at ?c ?b)))))
  (:action toggle
    :parameters (?c)
    :precondition (ready)
    :effect (and (lit ?c))))
)";

std::string chain_problem(bool branching) {
  std::string p =
      "(define (problem p) (:domain chain) (:objects c1 c2 v0 v1 v2 v3) (:init (ready) (on c1) (on c2)"
      " (at c1 v0) (at c2 v2) (next v0 v1) (next v1 v2) (next v2 v3)";
  if (branching) p += " (next v0 v2)";  // v0 has two successors: no map
  return p + ") (:goal (and (at c1 v3) (at c2 v3))))";
}

TEST(ValueMaps, StaticConditionsPickTheFamiliesAndTheMap) {
  const task::Task t = ground_text(kChainDomain, chain_problem(false));
  const task::OperatorId step = *artiplan::testing::find_operator(t, "(step)");
  // (on ?c) is static: both counters move; (lit ?c) is fluent, so step-if-lit keeps conditional effects.
  EXPECT_EQ(t.op(step).value_maps.size(), 2U);
  EXPECT_EQ(t.op(step).num_explicit_effects, 0U);
  const task::OperatorId lit = *artiplan::testing::find_operator(t, "(step-if-lit)");
  EXPECT_TRUE(t.op(lit).value_maps.empty());
  EXPECT_GT(t.op(lit).num_explicit_effects, 0U);
  for (const task::ConditionalEffectView e : {t.effect(t.op(lit).first_effect), t.effect(t.op(lit).first_effect + 1)})
    EXPECT_EQ(e.condition.size(), 2U) << "two fluent conditions: no shift";
  task::GroundingOptions off;
  off.value_maps = false;
  expect_same_task(t, ground_text(kChainDomain, chain_problem(false), off));
}

TEST(ValueMaps, TwoTargetsForOneSourceStayConditionalEffects) {
  const task::Task t = ground_text(kChainDomain, chain_problem(true));
  const task::OperatorId step = *artiplan::testing::find_operator(t, "(step)");
  EXPECT_TRUE(t.op(step).value_maps.empty());
  EXPECT_GT(t.op(step).num_explicit_effects, 0U);
  task::GroundingOptions off;
  off.value_maps = false;
  expect_same_task(t, ground_text(kChainDomain, chain_problem(true), off));
}

TEST(ValueMaps, TaskReportsItsMemory) {
  const task::Task t =
      ground_files(bundled("articulated/conditional-domain.pddl"), bundled("articulated/conditional-3joints-90.pddl"));
  EXPECT_GT(t.memory_bytes(), t.num_facts() * sizeof(task::FactInfo));
}

}  // namespace
