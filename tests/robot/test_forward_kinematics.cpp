// Forward kinematics of the shipped Baxter URDF against the reference poses of the fact sheet (0.1 mm).
#include <gtest/gtest.h>

#include "artiplan/robot/chain.hpp"
#include "baxter_fixture.hpp"

namespace artiplan::robot {
namespace {

using testing::baxter;

constexpr double position_tolerance = 1e-4;   // 0.1 mm
constexpr double quaternion_tolerance = 2e-4;  // the sheet gives 4 decimals

void expect_pose(const Eigen::Isometry3d& pose, const Eigen::Vector3d& position, const Eigen::Quaterniond& rotation) {
  EXPECT_LT((pose.translation() - position).norm(), position_tolerance)
      << "got " << pose.translation().transpose() << ", expected " << position.transpose();
  Eigen::Quaterniond actual(pose.linear());
  if (actual.dot(rotation) < 0) actual.coeffs() = -actual.coeffs();  // q and -q are the same rotation
  EXPECT_LT((actual.coeffs() - rotation.coeffs()).cwiseAbs().maxCoeff(), quaternion_tolerance)
      << "got " << actual.coeffs().transpose() << ", expected " << rotation.coeffs().transpose();
}

// Eigen's constructor takes (w, x, y, z); the sheet writes (x, y, z, w).
Eigen::Quaterniond xyzw(double x, double y, double z, double w) { return Eigen::Quaterniond(w, x, y, z); }

struct Reference {
  const char* name;
  Eigen::VectorXd left;
  Eigen::VectorXd right;
  Eigen::Vector3d left_hand;
  Eigen::Quaterniond left_rotation;
  Eigen::Vector3d right_hand;
  Eigen::Quaterniond right_rotation;
};

std::vector<Reference> references() {
  return {
      {"zero", Eigen::VectorXd::Zero(7), Eigen::VectorXd::Zero(7), {0.79746, 0.99246, 0.32098},
       xyzw(-0.2706, 0.6533, 0.2706, 0.6533), {0.79746, -0.99246, 0.32098}, xyzw(0.2706, 0.6533, -0.2706, 0.6533)},
      {"neutral", testing::neutral(), testing::neutral(), {0.63393, 0.82893, 0.21935},
       xyzw(-0.3821, 0.9225, 0.0212, 0.0512), {0.63393, -0.82893, 0.21935}, xyzw(0.3821, 0.9225, -0.0212, 0.0512)},
      {"untuck", testing::untuck_left(), testing::untuck_right(), {0.57123, 0.18079, 0.27115},
       xyzw(0.1408, 0.9896, 0.0117, 0.0255), {0.57123, -0.18079, 0.27115}, xyzw(-0.1408, 0.9896, -0.0117, 0.0255)},
  };
}

TEST(BaxterForwardKinematics, HandsMatchTheReferencePoses) {
  const KinematicChain left = baxter().chain("base", "left_hand");
  const KinematicChain right = baxter().chain("base", "right_hand");
  for (const Reference& reference : references()) {
    SCOPED_TRACE(reference.name);
    expect_pose(forward_kinematics(left, reference.left), reference.left_hand, reference.left_rotation);
    expect_pose(forward_kinematics(right, reference.right), reference.right_hand, reference.right_rotation);
  }
}

TEST(BaxterForwardKinematics, GripperEndpointIsTheElectricGripperFingertip) {
  // hand + 0.1577 m along the hand's z: the default extended_narrow fingers.
  const KinematicChain left = baxter().chain("base", "left_gripper");
  const Eigen::Quaterniond untuck_rotation = xyzw(0.1408, 0.9896, 0.0117, 0.0255);
  expect_pose(forward_kinematics(left, testing::untuck_left()), {0.57971, 0.18329, 0.11370}, untuck_rotation);
  expect_pose(forward_kinematics(left, testing::neutral()), {0.64626, 0.84126, 0.06262},
              xyzw(-0.3821, 0.9225, 0.0212, 0.0512));
}

TEST(BaxterForwardKinematics, ArmMountIsFixedAtZero) {
  expect_pose(baxter().pose_at_zero("base", "left_arm_mount"), {0.02465, 0.21965, 0.11859},
              xyzw(0, 0, 0.3827, 0.9239));
}

TEST(BaxterForwardKinematics, JacobianMatchesFiniteDifferences) {
  const KinematicChain chain = baxter().chain("base", "left_gripper");
  const Eigen::VectorXd q = testing::untuck_left();
  Eigen::Matrix<double, 6, Eigen::Dynamic> jacobian;
  const Eigen::Isometry3d pose = forward_kinematics(chain, q, jacobian);
  EXPECT_LT((pose.matrix() - forward_kinematics(chain, q).matrix()).norm(), 1e-12);
  const double h = 1e-6;
  for (Eigen::Index i = 0; i < 7; ++i) {
    Eigen::VectorXd moved = q;
    moved[i] += h;
    const Eigen::Isometry3d after = forward_kinematics(chain, moved);
    const Eigen::Vector3d linear = (after.translation() - pose.translation()) / h;
    const Eigen::AngleAxisd turn(after.linear() * pose.linear().transpose());
    const Eigen::Vector3d angular = turn.angle() * turn.axis() / h;
    EXPECT_LT((linear - jacobian.col(i).head<3>()).norm(), 1e-5) << "column " << i;
    EXPECT_LT((angular - jacobian.col(i).tail<3>()).norm(), 1e-5) << "column " << i;
  }
}

TEST(BaxterForwardKinematics, JointPositionsEndAtTheTip) {
  const KinematicChain chain = baxter().chain("base", "left_gripper");
  const auto positions = joint_positions(chain, testing::neutral());
  ASSERT_EQ(positions.size(), 8u);
  EXPECT_LT((positions.back() - forward_kinematics(chain, testing::neutral()).translation()).norm(), 1e-12);
  // The s0 frame of the fact sheet's DH table: (0.064027, 0.259027, 0.129626).
  EXPECT_LT((positions.front() - Eigen::Vector3d(0.064027, 0.259027, 0.129626)).norm(), 1e-4);
}

}  // namespace
}  // namespace artiplan::robot
