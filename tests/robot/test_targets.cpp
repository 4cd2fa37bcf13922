// Plan steps to joint targets on Baxter: grasp points on the link midpoints, arcs that end where the
// object's kinematic model puts the link, continuity, limits, the arm assignment and unreachable scenes.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

#include "artiplan/robot/targets.hpp"
#include "baxter_fixture.hpp"

namespace artiplan::robot {
namespace {

constexpr double millimetre = 1e-3;
constexpr double degree = std::numbers::pi / 180;

/// Midpoint and heading of link `link` (1-based) by plain trigonometry, independently of the module.
struct Expected {
  Eigen::Vector3d midpoint;
  double heading_deg;
};
Expected expected_link(const Scene& scene, const articulated::ArticulatedObject& object,
                       const std::vector<double>& absolute, std::size_t link, double along = 0.5) {
  const articulated::Pose2 base = scene.object_base.value_or(object.base);
  double x = base.x, y = base.y;
  for (std::size_t i = 0; i + 1 < link; ++i) {
    x += object.link_lengths[i] * std::cos((base.theta_deg + absolute[i]) * degree);
    y += object.link_lengths[i] * std::sin((base.theta_deg + absolute[i]) * degree);
  }
  const double heading = base.theta_deg + absolute[link - 1];
  x += object.link_lengths[link - 1] * along * std::cos(heading * degree);
  y += object.link_lengths[link - 1] * along * std::sin(heading * degree);
  const double yaw = scene.table.yaw_deg * degree;
  return {{scene.table.x + std::cos(yaw) * x - std::sin(yaw) * y, scene.table.y + std::sin(yaw) * x + std::cos(yaw) * y,
           scene.table.z + scene.grasp.height},
          scene.table.yaw_deg + heading};
}

/// Difference of two gripper yaws, where yaw and yaw+180° are the same grasp: in [0, 90].
double yaw_difference(double a_deg, double b_deg) {
  const double d = std::fmod(std::abs(a_deg - b_deg), 180.0);
  return std::min(d, 180.0 - d);
}

struct TargetsFixture {
  Scene scene;
  std::vector<Arm> arms = make_arms(testing::baxter(), scene);
  articulated::ArticulatedObject object{{0.12, 0.12, 0.12, 0.12, 0.12, 0.12, 0.12}, {0.0, -0.3, 90}};
  std::vector<double> initial = std::vector<double>(7, 0.0);

  std::vector<articulated::DecodedStep> steps(const std::vector<articulated::Rotation>& rotations) const {
    std::vector<articulated::DecodedStep> result;
    std::vector<double> absolute = initial;
    for (const articulated::Rotation& rotation : rotations) {
      absolute = articulated::apply_rotation(absolute, rotation);
      articulated::DecodedStep step;
      step.action.action = "rotate-j" + std::to_string(rotation.joint);
      step.rotation = rotation;
      step.absolute_after = absolute;
      result.push_back(std::move(step));
    }
    return result;
  }
  const KinematicChain& chain_of(const std::string& arm) const {
    return arm == arms[0].name ? arms[0].chain : arms[1].chain;
  }
};

void expect_pose_is_fk(const KinematicChain& chain, const GripperPose& pose, const Eigen::VectorXd& q) {
  const GripperPose fk = gripper_pose(chain, q);
  EXPECT_LT((fk.position - pose.position).norm(), 1e-9);
  EXPECT_NEAR(fk.yaw_deg, pose.yaw_deg, 1e-9);
  EXPECT_TRUE(chain.within_limits(q));
}

TEST(Targets, SevenLinkPlanGraspsMidpointsAndArcsEndWhereTheLinkEndsUp) {
  const TargetsFixture f;
  const std::vector<articulated::Rotation> rotations = {{4, 1, 90}, {7, -1, 90}, {2, -1, 90}, {1, 1, 90},
                                                        {6, 1, 90}, {3, -1, 90}, {5, 1, 90}};
  const auto steps = f.steps(rotations);
  const TargetsResult result = plan_targets(f.arms, f.scene, f.object, f.initial, steps);
  ASSERT_TRUE(result.feasible()) << result.infeasible.front().describe();
  ASSERT_EQ(result.steps.size(), steps.size());

  std::vector<double> before = f.initial;
  for (std::size_t s = 0; s < steps.size(); ++s) {
    SCOPED_TRACE("step " + std::to_string(s + 1));
    const StepTargets& step = result.steps[s];
    const std::size_t joint = rotations[s].joint;
    EXPECT_EQ(step.rotating.link, joint);  // the link right after the joint
    EXPECT_NE(step.rotating.arm, step.holding.arm);
    const KinematicChain& rotating = f.chain_of(step.rotating.arm);
    const KinematicChain& holding = f.chain_of(step.holding.arm);

    // The holder grips the upstream link along it, at its midpoint or held off it (away from the turned joint, for
    // room between the grippers); for j1 it holds nothing.
    if (joint == 1) {
      EXPECT_FALSE(step.holding.holds);
      EXPECT_EQ(step.holding.link, 0u);
    } else {
      EXPECT_TRUE(step.holding.holds);
      EXPECT_EQ(step.holding.link, joint - 1);
      EXPECT_GE(step.holding.along, 0.0);
      EXPECT_LE(step.holding.along, 0.5);
      const Expected held = expected_link(f.scene, f.object, before, joint - 1, step.holding.along);
      EXPECT_LT((step.holding.pose.position - held.midpoint).norm(), millimetre);
      EXPECT_LT(yaw_difference(step.holding.pose.yaw_deg, held.heading_deg), 0.5);
    }
    expect_pose_is_fk(holding, step.holding.pose, step.holding.q);

    const auto& waypoints = step.rotating.waypoints;
    ASSERT_GE(waypoints.size(), 5u);
    EXPECT_EQ(waypoints.front().kind, WaypointKind::pre_grasp);
    EXPECT_EQ(waypoints[1].kind, WaypointKind::grasp);
    EXPECT_EQ(waypoints[waypoints.size() - 2].kind, WaypointKind::release);
    EXPECT_EQ(waypoints.back().kind, WaypointKind::retreat);

    const double along = step.rotating.along;
    EXPECT_GE(along, 0.5);
    EXPECT_LE(along, 1.0);
    const Expected start = expected_link(f.scene, f.object, before, joint, along);
    EXPECT_LT((waypoints[1].pose.position - start.midpoint).norm(), millimetre);
    EXPECT_LT(yaw_difference(waypoints[1].pose.yaw_deg, start.heading_deg), 0.5);
    EXPECT_NEAR(waypoints[0].pose.position.z() - waypoints[1].pose.position.z(), f.scene.grasp.approach_height,
                millimetre);

    // Every arc waypoint on the circle about the joint; the last one on the same point of the link after the step.
    const Eigen::Vector3d pivot = expected_link(f.scene, f.object, before, joint, 0.0).midpoint;  // the joint
    const Waypoint* last_arc = nullptr;
    for (const Waypoint& waypoint : waypoints)
      if (waypoint.kind == WaypointKind::arc) {
        EXPECT_NEAR((waypoint.pose.position - pivot).norm(), f.object.link_lengths[joint - 1] * along, millimetre);
        EXPECT_TRUE(waypoint.gripper_closed);
        last_arc = &waypoint;
      }
    ASSERT_NE(last_arc, nullptr);
    const Expected after = expected_link(f.scene, f.object, steps[s].absolute_after, joint, along);
    EXPECT_LT((last_arc->pose.position - after.midpoint).norm(), millimetre);
    EXPECT_LT(yaw_difference(last_arc->pose.yaw_deg, after.heading_deg), 0.5);
    // The gripper turned with the link, by the step's angle in its direction.
    const double turned = last_arc->pose.yaw_deg - waypoints[1].pose.yaw_deg;
    EXPECT_LT(yaw_difference(turned, rotations[s].direction * rotations[s].angle_deg), 0.5);

    // Poses are the FK of the angles given; no joint jumps once the approach starts.
    for (std::size_t w = 0; w < waypoints.size(); ++w) {
      expect_pose_is_fk(rotating, waypoints[w].pose, waypoints[w].q);
      if (w > 0) {
        EXPECT_LE((waypoints[w].q - waypoints[w - 1].q).cwiseAbs().maxCoeff(), f.scene.grasp.max_joint_step)
            << "waypoint " << w;
      }
    }
    before = steps[s].absolute_after;
  }
}

TEST(Targets, ArcStepsAreSmall) {
  const TargetsFixture f;
  const TargetsResult result = plan_targets(f.arms, f.scene, f.object, f.initial, f.steps({{4, 1, 90}}));
  ASSERT_TRUE(result.feasible());
  const auto& waypoints = result.steps[0].rotating.waypoints;
  std::size_t arcs = 0;
  for (std::size_t w = 2; w < waypoints.size(); ++w) {
    if (waypoints[w].kind != WaypointKind::arc) continue;
    ++arcs;
    EXPECT_LT((waypoints[w].q - waypoints[w - 1].q).cwiseAbs().maxCoeff(), 0.2) << "arc waypoint " << w;
    EXPECT_LT(yaw_difference(waypoints[w].pose.yaw_deg, waypoints[w - 1].pose.yaw_deg), 5.5);
  }
  EXPECT_EQ(arcs, 18u);  // 90° in steps of at most 5°
}

TEST(Targets, TheArmThatCanReachRotates) {
  // Far to the robot's left only the left arm gets to the object; turning j1 needs no holder, so the right
  // arm waits at its park pose, out of the way.
  TargetsFixture f;
  f.scene.object_base = articulated::Pose2{-0.05, 0.55, 0};
  const TargetsResult result = plan_targets(f.arms, f.scene, f.object, f.initial, f.steps({{1, 1, 30}}));
  ASSERT_TRUE(result.feasible()) << result.infeasible.front().describe();
  EXPECT_EQ(result.steps[0].rotating.arm, "left");
  EXPECT_EQ(result.steps[0].holding.arm, "right");
  EXPECT_FALSE(result.steps[0].holding.holds);
  EXPECT_EQ(result.steps[0].holding.q, f.arms[1].park);
  EXPECT_FALSE(f.arms[1].park.isApprox(f.arms[1].start));
}

TEST(Targets, ConsecutiveStepsStartWhereThePreviousEnded) {
  // Each step's joint motion is counted from where the previous step left both arms (the holder at its hold,
  // the rotator at its retreat), so that is where its IK was seeded.
  const TargetsFixture f;
  const TargetsResult result =
      plan_targets(f.arms, f.scene, f.object, f.initial, f.steps({{5, 1, 90}, {6, -1, 90}, {3, 1, 90}}));
  ASSERT_TRUE(result.feasible());
  ASSERT_EQ(result.steps.size(), 3u);
  std::map<std::string, Eigen::VectorXd> at = {{f.arms[0].name, f.arms[0].start}, {f.arms[1].name, f.arms[1].start}};
  for (const StepTargets& step : result.steps) {
    double motion = (step.holding.q - at[step.holding.arm]).cwiseAbs().sum();
    Eigen::VectorXd previous = at[step.rotating.arm];
    for (const Waypoint& waypoint : step.rotating.waypoints) {
      motion += (waypoint.q - previous).cwiseAbs().sum();
      previous = waypoint.q;
    }
    EXPECT_NEAR(step.joint_motion, motion, 1e-9) << "step " << step.index;
    at[step.holding.arm] = step.holding.q;
    at[step.rotating.arm] = previous;
  }
  const std::string json = write_targets(result, "baxter");
  EXPECT_NE(json.find("\"format\": \"artiplan-targets\""), std::string::npos);
  EXPECT_NE(json.find("\"left_s0\""), std::string::npos);
  EXPECT_NE(json.find("\"kind\": \"pre_grasp\""), std::string::npos);
}

TEST(Targets, UnreachableSceneIsReportedWithArmPoseAndReason) {
  TargetsFixture f;
  f.scene.table.x = 1.6;  // the object is beyond either arm's reach
  const auto steps = f.steps({{4, 1, 90}, {2, -1, 90}});
  const TargetsResult first_only = plan_targets(f.arms, f.scene, f.object, f.initial, steps);
  ASSERT_FALSE(first_only.feasible());
  ASSERT_EQ(first_only.infeasible.size(), 1u);
  const InfeasibleStep& infeasible = first_only.infeasible[0];
  EXPECT_EQ(infeasible.index, 1u);
  ASSERT_GE(infeasible.failures.size(), 2u);  // both assignments
  for (const ArmFailure& failure : infeasible.failures) EXPECT_EQ(failure.reason, FailureReason::out_of_reach);
  const std::string text = infeasible.describe();
  EXPECT_NE(text.find("step 1 (rotate-j4) (j4 +90 deg): no arm assignment reaches it"), std::string::npos) << text;
  EXPECT_NE(text.find("left arm holding l3: grasp at (1.6"), std::string::npos) << text;
  EXPECT_NE(text.find("out of reach"), std::string::npos) << text;

  TargetOptions every;
  every.all_infeasible = true;
  const TargetsResult all = plan_targets(f.arms, f.scene, f.object, f.initial, steps, every);
  ASSERT_EQ(all.infeasible.size(), 2u);
  EXPECT_EQ(all.infeasible[1].index, 2u);
  const std::string json = write_targets(all, "baxter");
  EXPECT_NE(json.find("\"feasible\": false"), std::string::npos);
  EXPECT_NE(json.find("\"reason\": \"out of reach\""), std::string::npos);
}

TEST(Targets, StepsThatDoNotFitTheObjectAreRejected) {
  const TargetsFixture f;
  auto steps = f.steps({{2, 1, 90}});
  steps[0].rotation.joint = 9;
  EXPECT_THROW((void)plan_targets(f.arms, f.scene, f.object, f.initial, steps), std::invalid_argument);
  EXPECT_THROW((void)plan_targets(f.arms, f.scene, f.object, std::vector<double>(3, 0.0), {}), std::invalid_argument);
}

TEST(Targets, StartOutsideTheLimitsIsASceneError) {
  Scene scene;
  scene.arms[0].start = {{"left_e1", -1.0}};
  EXPECT_THROW((void)make_arms(testing::baxter(), scene), SceneError);
  scene.arms[0].start = {{"left_knee", 0.0}};
  EXPECT_THROW((void)make_arms(testing::baxter(), scene), SceneError);
}

}  // namespace
}  // namespace artiplan::robot
