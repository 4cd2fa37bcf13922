// The storyboard draws both arms from above at every step's grasp.
#include <gtest/gtest.h>

#include <algorithm>

#include "artiplan/pipeline/storyboard.hpp"
#include "artiplan/robot/urdf.hpp"

namespace artiplan::pipeline {
namespace {

TEST(StoryboardArms, EveryStepShowsBothArmsFromAbove) {
  const robot::Scene scene;
  const auto model = robot::RobotModel::from_file(std::string(ARTIPLAN_SOURCE_DIR) + "/robots/baxter.urdf");
  const auto arms = robot::make_arms(model, scene);
  const auto geometry =
      robot::load_collision_geometry(std::string(ARTIPLAN_SOURCE_DIR) + "/robots/baxter_collision.json");
  const articulated::ArticulatedObject object{{0.2, 0.2, 0.2}, {-0.05, -0.35, 90}};
  const std::vector<double> initial{0, 0, 0};
  std::vector<articulated::DecodedStep> steps(1);
  steps[0].rotation = {3, 1, 90};
  steps[0].absolute_after = articulated::apply_rotation(initial, steps[0].rotation);
  const robot::TargetsResult targets = robot::plan_targets(arms, scene, object, initial, steps);
  ASSERT_TRUE(targets.feasible());
  const robot::CollisionChecker checker(geometry, arms, scene, object);
  std::vector<StoryboardPanel> panels = plan_panels(initial, steps);
  add_arm_footprints(panels, targets, checker, scene);
  ASSERT_EQ(panels[0].arms.size(), 2u);
  EXPECT_TRUE(panels[1].arms.empty());  // the final configuration: no grasp
  for (const ArmFootprint& arm : panels[0].arms) {
    EXPECT_GT(arm.outlines.size(), 10u);
    // The rotating arm's fingers are over l3's midpoint (table frame (-0.05, -0.35 + 0.5)), the holder's over l2's.
    const articulated::Point2 target = arm.holds ? articulated::Point2{-0.05, -0.05} : articulated::Point2{-0.05, 0.15};
    const bool over = std::any_of(arm.outlines.begin(), arm.outlines.end(), [&](const auto& outline) {
      return std::any_of(outline.begin(), outline.end(), [&](const articulated::Point2& p) {
        return std::hypot(p.x - target.x, p.y - target.y) < 0.05;
      });
    });
    EXPECT_TRUE(over) << arm.arm;
  }
  const std::string svg = storyboard_svg(object, panels, initial, "arms");
  EXPECT_NE(svg.find("<polygon"), std::string::npos);
  EXPECT_NE(svg.find("clip-path"), std::string::npos);
}

}  // namespace
}  // namespace artiplan::pipeline
