// Reading problems and plans back into physical terms; the closed-form optimum.

#include <gtest/gtest.h>

#include "artiplan/articulated/decoding.hpp"
#include "test_support.hpp"

namespace artiplan::articulated {
namespace {

using testing::parse;

const char* const basic_three = R"(
(define (problem p) (:domain articulated-basic)
  (:objects l0 l1 l2 l3 - link j1 j2 j3 - joint d0 d90 d180 d270 - angle)
  (:init (connected j1 l0) (connected j1 l1) (connected j2 l1) (connected j2 l2) (connected j3 l2)
         (connected j3 l3)
         (angle-before d0 d90) (angle-before d90 d180) (angle-before d180 d270) (angle-before d270 d0)
         (angle-joint d0 j1) (angle-joint d90 j2) (angle-joint d0 j3))
  (:goal (and (angle-joint d90 j1))))
)";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::string decode_error(Model model, const std::string& text) {
  try {
    decode_problem(testing::domain(model), parse(model, text));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(DecodeProblem, FreeGoalJointsKeepTheirInitialValue) {
  const DecodedProblem d = decode_problem(testing::domain(Model::basic), parse(Model::basic, basic_three));
  EXPECT_EQ(d.initial_absolute, (std::vector<double>{0, 90, 90}));
  // j1 turns to 90; j2 and j3 keep their relative angles 90 and 0.
  EXPECT_EQ(d.goal_absolute, (std::vector<double>{90, 180, 180}));
}

TEST(DecodeProblem, ObjectNamesNeedNotFollowTheGenerator) {
  std::string text = basic_three;
  for (auto [from, to] : std::vector<std::pair<std::string, std::string>>{{"l1", "base"}, {"j3", "tip-joint"}}) {
    for (auto at = text.find(from); at != std::string::npos; at = text.find(from)) text.replace(at, from.size(), to);
  }
  const DecodedProblem d = decode_problem(testing::domain(Model::basic), parse(Model::basic, text));
  EXPECT_EQ(d.link_names, (std::vector<std::string>{"l0", "base", "l2", "l3"}));
  EXPECT_EQ(d.joint_names.back(), "tip-joint");
  EXPECT_EQ(d.initial_absolute, (std::vector<double>{0, 90, 90}));
}

TEST(DecodeProblem, SaysWhyAProblemIsNotAnArticulatedObject) {
  EXPECT_NE(decode_error(Model::basic, replaced(basic_three, "(angle-joint d90 j2)", "")).find("j2 no angle-joint"),
            std::string::npos);
  EXPECT_NE(decode_error(Model::basic, replaced(basic_three, "(angle-before d270 d0)", "")).find("one cycle"),
            std::string::npos);
  EXPECT_NE(
      decode_error(Model::basic, replaced(basic_three, "(connected j3 l3)", "(connected j3 l1)")).find("not a chain"),
      std::string::npos);
  EXPECT_NE(decode_error(Model::basic, replaced(basic_three, "(connected j3 l3)", "")).find("j3 connects 1 links"),
            std::string::npos);
  EXPECT_NE(decode_error(Model::basic, replaced(basic_three, "(:goal (and (angle-joint d90 j1)))",
                                                "(:goal (and (angle-joint d90 j1) (angle-joint d0 j1)))"))
                .find("two angles"),
            std::string::npos);
  EXPECT_NE(decode_error(Model::basic, replaced(basic_three, "(:goal (and (angle-joint d90 j1)))",
                                                "(:goal (not (angle-joint d90 j1)))"))
                .find("conjunction of angle-joint"),
            std::string::npos);
  EXPECT_NE(decode_error(Model::basic, replaced(basic_three, "(angle-before d90 d180)", "(angle-before d90 d0)"))
                .find("two predecessors"),
            std::string::npos);
  // Angle names that contradict the cycle's order.
  EXPECT_NE(decode_error(Model::basic,
                         replaced(basic_three, "(angle-before d0 d90) (angle-before d90 d180) (angle-before d180 d270)",
                                  "(angle-before d0 d180) (angle-before d180 d90) (angle-before d90 d270)"))
                .find("by its place"),
            std::string::npos);
}

TEST(DecodeProblem, ConditionalProblemsMustListTheFaithfulAffectedFacts) {
  const std::string good = encode_problem(Model::conditional, ProblemSpec{"p", 3, 90, {0, 0, 0}, {1, 0, 0}, ""});
  EXPECT_EQ(decode_error(Model::conditional, good), "");
  // Fig. 5 read literally (only the rotated link l_i as ?link1) leaves the other grounding unphysical.
  EXPECT_NE(decode_error(Model::conditional, replaced(good, "(affected j3 l1 j2)", "")).find("is missing"),
            std::string::npos);
  EXPECT_NE(
      decode_error(Model::conditional, replaced(good, "(affected j3 l1 j2)", "(affected j3 l1 j2) (affected j1 l1 j2)"))
          .find("not physical"),
      std::string::npos);
}

TEST(DecodePlan, BothGroundingsOfARotationAreTheSamePhysicalStep) {
  for (Model model : {Model::basic, Model::conditional}) {
    const DecodedProblem d = decode_problem(
        testing::domain(model), parse(model, encode_problem(model, ProblemSpec{"p", 3, 90, {0, 1, 1}, {0, 0, 0}, ""})));
    // The value the model stores for j2: relative 90 (basic) or l2's orientation 90 (conditional).
    const std::vector<DecodedStep> steps = decode_plan(d, {{"increase-angle", {"l1", "l2", "j2", "d90", "d180"}, {}},
                                                           {"decrease-angle", {"l2", "l1", "j2", "d180", "d90"}, {}},
                                                           {"DECREASE-ANGLE", {"L0", "L1", "J1", "D0", "D270"}, {}}});
    ASSERT_EQ(steps.size(), 3u);
    EXPECT_EQ(steps[0].rotation.joint, 2u);
    EXPECT_EQ(steps[0].rotation.direction, 1);
    EXPECT_EQ(steps[0].rotation.angle_deg, 90);
    EXPECT_EQ(steps[0].absolute_after, (std::vector<double>{0, 180, 180}));
    EXPECT_EQ(steps[1].absolute_after, (std::vector<double>{0, 90, 90}));
    EXPECT_EQ(steps[2].rotation.direction, -1);
    EXPECT_EQ(steps[2].absolute_after, (std::vector<double>{270, 0, 0}));
    EXPECT_EQ(steps[2].absolute_after, apply_rotation(steps[1].absolute_after, steps[2].rotation));
  }
}

TEST(DecodePlan, NamesTheStepThatIsNotARotation) {
  const DecodedProblem d = decode_problem(testing::domain(Model::basic), parse(Model::basic, basic_three));
  auto error = [&](const std::vector<std::pair<std::string, std::vector<std::string>>>& steps) {
    plan::Plan plan;
    for (const auto& [action, arguments] : steps) plan.push_back(plan::PlanStep{action, arguments, {}});
    try {
      decode_plan(d, plan);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error({{"pick-up", {"l1"}}}).find("plan step 1 (pick-up l1): not a rotation"), std::string::npos);
  EXPECT_NE(error({{"increase-angle", {"l0", "l1", "j1", "d0", "d90"}},
                   {"increase-angle", {"l0", "l2", "j1", "d90", "d180"}}})
                .find("plan step 2"),
            std::string::npos);
  EXPECT_NE(error({{"increase-angle", {"l0", "l1", "j1", "d90", "d180"}}}).find("is 0 degrees here"),
            std::string::npos);
  EXPECT_NE(error({{"increase-angle", {"l0", "l1", "j1", "d0", "d180"}}}).find("not one step after"),
            std::string::npos);
  EXPECT_NE(error({{"increase-angle", {"l0", "l1", "j9", "d0", "d90"}}}).find("j9 is not a joint"), std::string::npos);
  EXPECT_NE(error({{"increase-angle", {"l0", "l1"}}}).find("5 arguments"), std::string::npos);
}

TEST(DecodeState, ReadsEitherModelsAngles) {
  DecodedProblem basic;
  basic.model = Model::basic;
  basic.granularity_deg = 90;
  basic.joints = 2;
  EXPECT_EQ(decode_state(basic, {"(angle-joint d90 j1)", "(connected j1 l0)", "(angle-joint d270 j2)"}),
            (std::vector<double>{90, 0}));
  DecodedProblem conditional = basic;
  conditional.model = Model::conditional;
  EXPECT_EQ(decode_state(conditional, {"(angle-joint d90 j1)", "(angle-joint d270 j2)"}),
            (std::vector<double>{90, 270}));
  EXPECT_THROW(decode_state(basic, {"(angle-joint d90 j1)"}), std::invalid_argument);
  EXPECT_THROW(decode_state(basic, {"(angle-joint d90 j1)", "(angle-joint d0 j1)", "(angle-joint d0 j2)"}),
               std::invalid_argument);
}

TEST(OptimalPlanLength, ShorterWayRoundPerJointOnTheRelativeAngle) {
  EXPECT_EQ(optimal_plan_length({0, 0, 0}, {0, 0, 0}, 90), 0u);
  // Turning j1 by 90 keeps the shape: one step, although every link's orientation changed.
  EXPECT_EQ(optimal_plan_length({0, 0, 0}, {90, 90, 90}, 90), 1u);
  EXPECT_EQ(optimal_plan_length({0, 0, 0}, {270, 270, 270}, 90), 1u);
  EXPECT_EQ(optimal_plan_length({0, 0}, {180, 180}, 90), 2u);
  // j2 must turn 150 degrees one way or 210 the other: 5 steps of 30.
  EXPECT_EQ(optimal_plan_length({0, 0}, {0, 150}, 30), 5u);
  EXPECT_EQ(optimal_plan_length({0, 0}, {0, 210}, 30), 5u);
  EXPECT_EQ(optimal_plan_length({90, 180}, {0, 0}, 90), 2u);
  EXPECT_THROW(optimal_plan_length({0}, {45}, 90), std::invalid_argument);
  EXPECT_THROW(optimal_plan_length({0}, {0, 0}, 90), std::invalid_argument);
  EXPECT_THROW(optimal_plan_length({0}, {0}, 0), std::invalid_argument);
}

}  // namespace
}  // namespace artiplan::articulated
