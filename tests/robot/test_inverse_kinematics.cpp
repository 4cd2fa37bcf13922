// Inverse kinematics: round trips from random configurations, joint limits, continuity and failure kinds.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <iostream>
#include <random>

#include "artiplan/robot/ik.hpp"
#include "baxter_fixture.hpp"

namespace artiplan::robot {
namespace {

Eigen::VectorXd random_within_limits(const KinematicChain& chain, std::mt19937_64& engine) {
  Eigen::VectorXd q(static_cast<Eigen::Index>(chain.dof()));
  for (std::size_t i = 0; i < chain.dof(); ++i) {
    const double unit = static_cast<double>(engine() >> 11) * 0x1.0p-53;
    q[static_cast<Eigen::Index>(i)] = chain.joints[i].lower + unit * (chain.joints[i].upper - chain.joints[i].lower);
  }
  return q;
}

/// A top-down gripper pose: tool z pointing down, tool x along `yaw` in the base frame.
Eigen::Isometry3d top_down(const Eigen::Vector3d& position, double yaw) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(std::numbers::pi,
                                                                                         Eigen::Vector3d::UnitX()))
                      .toRotationMatrix();
  pose.translation() = position;
  return pose;
}

TEST(InverseKinematics, RoundTripsFromRandomConfigurations) {
  // Every target is the FK of a configuration within limits, so every one is reachable; the solver starts
  // from the untuck pose, as a plan's first waypoint does.
  const KinematicChain chain = testing::baxter().chain("base", "left_gripper");
  const IkOptions options;
  std::mt19937_64 engine(42);
  const int samples = 400;
  int solved = 0;
  for (int sample = 0; sample < samples; ++sample) {
    const Eigen::Isometry3d target = forward_kinematics(chain, random_within_limits(chain, engine));
    const IkResult result = solve_ik(chain, target, testing::untuck_left(), options);
    ASSERT_TRUE(chain.within_limits(result.q)) << "sample " << sample << ": " << result.q.transpose();
    if (!result.ok()) continue;
    ++solved;
    const Eigen::Isometry3d reached = forward_kinematics(chain, result.q);
    EXPECT_LE(position_distance(reached, target), options.position_tolerance) << "sample " << sample;
    EXPECT_LE(orientation_distance(reached, target), options.orientation_tolerance) << "sample " << sample;
  }
  std::cout << "[ INFO     ] " << solved << " of " << samples << " round trips solved\n";
  EXPECT_GE(solved, samples * 99 / 100) << solved << " of " << samples << " reachable poses solved";
}

TEST(InverseKinematics, RightArmSolvesTopDownGraspsOnTheTable) {
  const KinematicChain chain = testing::baxter().chain("base", "right_gripper");
  int solved = 0, total = 0;
  for (double x = 0.55; x <= 0.80; x += 0.05)
    for (double y = -0.35; y <= 0.15; y += 0.1)
      for (double yaw = -std::numbers::pi / 2; yaw < std::numbers::pi / 2; yaw += std::numbers::pi / 4) {
        ++total;
        const IkResult result = solve_ik(chain, top_down({x, y, -0.14}, yaw), testing::untuck_right());
        if (result.ok()) ++solved;
      }
  EXPECT_EQ(solved, total);
}

TEST(InverseKinematics, SeededSolutionsStayCloseAlongAPath) {
  // Small steps along a line, each seeded from the previous solution: no joint jumps.
  const KinematicChain chain = testing::baxter().chain("base", "left_gripper");
  Eigen::VectorXd q = testing::untuck_left();
  bool first = true;
  for (double y = 0.30; y >= -0.10; y -= 0.01) {
    const IkResult result = solve_ik(chain, top_down({0.65, y, -0.14}, 0.3), q);
    ASSERT_TRUE(result.ok()) << "y=" << y;
    if (!first) {
      EXPECT_LT((result.q - q).cwiseAbs().maxCoeff(), 0.15) << "y=" << y;
    }
    q = result.q;
    first = false;
  }
}

TEST(InverseKinematics, IsDeterministic) {
  const KinematicChain chain = testing::baxter().chain("base", "left_gripper");
  const Eigen::Isometry3d target = top_down({0.6, 0.5, -0.10}, 1.0);
  const Eigen::VectorXd far_seed = Eigen::VectorXd::Zero(7);
  const IkResult first = solve_ik(chain, target, far_seed);
  const IkResult second = solve_ik(chain, target, far_seed);
  EXPECT_EQ(first.status, second.status);
  EXPECT_EQ(first.q, second.q);
  EXPECT_EQ(first.attempts, second.attempts);
}

TEST(InverseKinematics, FarPoseIsOutOfReach) {
  const KinematicChain chain = testing::baxter().chain("base", "left_gripper");
  const IkResult result = solve_ik(chain, top_down({1.6, 0.3, -0.14}, 0), testing::untuck_left());
  EXPECT_EQ(result.status, IkStatus::out_of_reach);
  EXPECT_TRUE(chain.within_limits(result.q));
  EXPECT_STREQ(to_string(result.status), "out of reach");
}

TEST(InverseKinematics, PoseOnlyReachableOutsideTheLimitsIsJointLimits) {
  // The planar test arm (shoulder limited to ±2 rad, links 0.3 m and 0.2 m, slider 0..0.1 m, tool 0.05 m):
  // the pose of shoulder 3 rad, elbow 0, slider 0.05 needs, with the shoulder inside its limits, a slider
  // travel of 0 or 0.6 m; so the geometry reaches it, the limits forbid it.
  const RobotModel model = RobotModel::from_file(std::string(ARTIPLAN_TEST_DATA_DIR) + "/robot/planar_arm.urdf");
  const KinematicChain chain = model.chain("world", "tool");
  const Eigen::Isometry3d target = forward_kinematics(chain, testing::joints({3.0, 0.0, 0.05}));
  const Eigen::VectorXd seed = testing::joints({0.0, 0.0, 0.0});
  const IkResult result = solve_ik(chain, target, seed);
  EXPECT_EQ(result.status, IkStatus::joint_limits);
  EXPECT_TRUE(chain.within_limits(result.q)) << result.q.transpose();
  EXPECT_STREQ(to_string(result.status), "joint limits");
  // The same arm asked to leave its plane: out of reach whatever the limits.
  Eigen::Isometry3d lifted = target;
  lifted.translation().z() += 0.1;
  EXPECT_EQ(solve_ik(chain, lifted, seed).status, IkStatus::out_of_reach);
  // Inside the limits the same kind of pose is solved.
  const Eigen::Isometry3d inside = forward_kinematics(chain, testing::joints({1.5, -0.7, 0.05}));
  EXPECT_TRUE(solve_ik(chain, inside, seed).ok());
}

}  // namespace
}  // namespace artiplan::robot
