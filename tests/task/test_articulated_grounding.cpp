// The seed paper's two models: exact task sizes (counted by hand), static predicates gone, and the
// "each joint has exactly one angle" mutex groups in both (the conditional one through its when-effects).

#include <gtest/gtest.h>

#include "grounding_helpers.hpp"

using namespace artiplan;
using artiplan::testing::bundled;
using artiplan::testing::ground_files;

namespace {

void expect_one_angle_per_joint(const task::Task& t, std::size_t joints, std::size_t angles) {
  ASSERT_EQ(t.num_variables(), joints);
  for (const task::Variable& v : t.variables()) {
    EXPECT_EQ(v.facts.size(), angles) << v.name;
    EXPECT_FALSE(v.has_none_value) << v.name << ": every joint always has exactly one angle";
    const std::string joint = t.fact(v.facts.front()).name.substr(t.fact(v.facts.front()).name.rfind(' '));
    for (task::FactId f : v.facts) {
      EXPECT_TRUE(t.fact(f).name.starts_with("(angle-joint ")) << t.fact(f).name;
      EXPECT_TRUE(t.fact(f).name.ends_with(joint)) << t.fact(f).name << " is not about" << joint;
    }
  }
}

TEST(ArticulatedGrounding, BasicModelSizes) {
  task::GroundingStatistics stats;
  const task::Task t =
      ground_files(bundled("articulated/basic-domain.pddl"), bundled("articulated/basic-3joints-90.pddl"), {}, &stats);
  // 3 joints x 4 angles; connected (6) and angle-before (4) are static
  EXPECT_EQ(t.num_facts(), 12U);
  EXPECT_EQ(stats.static_facts, 10U);
  EXPECT_EQ(artiplan::testing::count_facts_with_prefix(t, "(connected"), 0U);
  EXPECT_EQ(artiplan::testing::count_facts_with_prefix(t, "(angle-before"), 0U);
  // per joint: 2 link orders x 4 start angles, for each direction; the two link orders are identical
  EXPECT_EQ(t.num_operators(), 24U);
  EXPECT_EQ(stats.duplicate_operators, 24U);
  EXPECT_EQ(t.num_conditional_effects(), 0U);
  EXPECT_EQ(artiplan::testing::count_operators(t, "increase-angle"), 12U);
  expect_one_angle_per_joint(t, 3, 4);
  EXPECT_EQ(t.goal().size(), 3U);
  EXPECT_EQ(t.initial_facts().size(), 3U);
  EXPECT_FALSE(t.has_action_costs());
}

TEST(ArticulatedGrounding, BasicModelWithoutMerging) {
  task::GroundingOptions options;
  options.merge_duplicate_operators = false;
  const task::Task t = ground_files(bundled("articulated/basic-domain.pddl"),
                                    bundled("articulated/basic-3joints-90.pddl"), options);
  EXPECT_EQ(t.num_operators(), 48U);
  EXPECT_TRUE(artiplan::testing::find_operator(t, "(increase-angle l0 l1 j1 d0 d90)").has_value());
  EXPECT_TRUE(artiplan::testing::find_operator(t, "(increase-angle l1 l0 j1 d0 d90)").has_value());
  const task::OperatorView o = t.op(*artiplan::testing::find_operator(t, "(increase-angle l0 l1 j1 d0 d90)"));
  ASSERT_EQ(o.precondition.size(), 1U);  // only the fluent angle: the static ones are gone
  EXPECT_EQ(t.fact(o.precondition[0].fact).name, "(angle-joint d0 j1)");
  ASSERT_EQ(o.add.size(), 1U);
  EXPECT_EQ(t.fact(o.add[0]).name, "(angle-joint d90 j1)");
  ASSERT_EQ(o.del.size(), 1U);
  EXPECT_EQ(t.fact(o.del[0]).name, "(angle-joint d0 j1)");
}

TEST(ArticulatedGrounding, ConditionalModelSizes) {
  task::GroundingStatistics stats;
  const task::Task t = ground_files(bundled("articulated/conditional-domain.pddl"),
                                    bundled("articulated/conditional-3joints-90.pddl"), {}, &stats);
  EXPECT_EQ(t.num_facts(), 12U);
  EXPECT_EQ(stats.static_facts, 16U);  // + 6 affected facts
  EXPECT_EQ(artiplan::testing::count_facts_with_prefix(t, "(affected"), 0U);
  EXPECT_EQ(t.num_operators(), 24U);
  // an operator on j1 moves j2 and j3 (4 start angles each), on j2 moves j3, on j3 nothing:
  // (8 + 4 + 0) per start angle x 4 start angles x 2 directions
  EXPECT_EQ(t.num_conditional_effects(), 96U);
  for (std::size_t e = 0; e < t.num_conditional_effects(); ++e) {
    const task::ConditionalEffectView v = t.effect(static_cast<task::EffectId>(e));
    ASSERT_EQ(v.condition.size(), 1U);  // affected, angle-before and (not (= ...)) are evaluated away
    EXPECT_TRUE(v.condition[0].positive);
    ASSERT_EQ(v.add.size(), 1U);
    ASSERT_EQ(v.del.size(), 1U);
    EXPECT_EQ(v.del[0], v.condition[0].fact);
  }
  expect_one_angle_per_joint(t, 3, 4);
}

TEST(ArticulatedGrounding, MutexAnalysisCanBeSwitchedOff) {
  task::GroundingOptions options;
  options.find_mutex_groups = false;
  const task::Task t = ground_files(bundled("articulated/conditional-domain.pddl"),
                                    bundled("articulated/conditional-3joints-90.pddl"), options);
  EXPECT_EQ(t.num_variables(), 12U);
  for (const task::Variable& v : t.variables()) EXPECT_EQ(v.domain_size(), 2U);
}

TEST(ArticulatedGrounding, ConditionalEffectsOfOneOperator) {
  const task::Task t = ground_files(bundled("articulated/conditional-domain.pddl"),
                                    bundled("articulated/conditional-3joints-90.pddl"));
  // Whichever link order was kept, rotating j1 up from 0 carries j2 and j3 along.
  std::optional<task::OperatorId> id = artiplan::testing::find_operator(t, "(increase-angle l0 l1 j1 d0 d90)");
  if (!id) id = artiplan::testing::find_operator(t, "(increase-angle l1 l0 j1 d0 d90)");
  ASSERT_TRUE(id.has_value());
  const task::OperatorView o = t.op(*id);
  EXPECT_EQ(o.num_effects, 8U);
  bool found = false;
  for (std::uint32_t k = 0; k < o.num_effects; ++k) {
    const task::ConditionalEffectView e = t.effect(o.first_effect + k);
    EXPECT_EQ(e.owner, *id);
    if (t.fact(e.condition[0].fact).name == "(angle-joint d270 j3)") {
      found = true;
      EXPECT_EQ(t.fact(e.add[0]).name, "(angle-joint d0 j3)");  // cyclic: 270 + 90 = 0
    }
  }
  EXPECT_TRUE(found);
}

}  // namespace
