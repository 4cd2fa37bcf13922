// Loading URDFs and extracting serial chains: Baxter's arms, another robot, and the errors for bad input.
#include <gtest/gtest.h>

#include <cmath>

#include "artiplan/robot/urdf.hpp"
#include "baxter_fixture.hpp"

namespace artiplan::robot {
namespace {

std::string planar_arm_path() { return std::string(ARTIPLAN_TEST_DATA_DIR) + "/robot/planar_arm.urdf"; }

/// The message of the RobotModelError that `action` throws ("" when it throws none).
template <typename Action>
std::string error_of(Action action) {
  try {
    action();
  } catch (const RobotModelError& error) {
    return error.what();
  }
  return "";
}

TEST(UrdfChain, BaxterArmsHaveTheSevenArmJoints) {
  const RobotModel& model = testing::baxter();
  EXPECT_EQ(model.name(), "baxter");
  EXPECT_EQ(model.root_link(), "base");
  for (const std::string side : {"left", "right"}) {
    const KinematicChain chain = model.chain("base", side + "_gripper");
    std::vector<std::string> expected;
    for (const char* joint : {"s0", "s1", "e0", "e1", "w0", "w1", "w2"}) expected.push_back(side + "_" + joint);
    EXPECT_EQ(chain.joint_names(), expected);
    EXPECT_NEAR(chain.joints[3].lower, -0.05, 1e-12);  // e1
    EXPECT_NEAR(chain.joints[3].upper, 2.618, 1e-12);
    // hand + gripper base + fingers: 0.11355 + 0.025 + 0.1327 along z after w2.
    EXPECT_NEAR(chain.tip_offset.translation().z(), 0.27125, 1e-12);
  }
}

TEST(UrdfChain, AnotherRobotWorksWithItsOwnUrdf) {
  const RobotModel model = RobotModel::from_file(planar_arm_path());
  const KinematicChain chain = model.chain("world", "tool");
  ASSERT_EQ(chain.dof(), 3u);
  EXPECT_EQ(chain.joints[1].type, ChainJoint::Type::continuous);
  EXPECT_FALSE(chain.joints[1].limited());
  EXPECT_EQ(chain.joints[2].type, ChainJoint::Type::prismatic);
  // Folded fixed joints: the mount offset sits in the first joint's origin, the tool in the tip offset.
  EXPECT_TRUE(chain.joints[0].origin.translation().isApprox(Eigen::Vector3d(0.1, 0, 0.5)));
  Eigen::VectorXd q(3);
  q << std::numbers::pi / 2, -std::numbers::pi / 2, 0.1;
  // Shoulder turns the arm to +y (0.3 m), elbow back to +x: fore 0.2 + slide 0.1 + tool 0.05.
  const Eigen::Vector3d tip = forward_kinematics(chain, q).translation();
  EXPECT_LT((tip - Eigen::Vector3d(0.1 + 0.35, 0.3, 0.5)).norm(), 1e-12) << tip.transpose();
  EXPECT_NEAR(reach_bound(chain), 0.3 + 0.2 + 0.1 + 0.05, 1e-12);
  // A sub-chain that starts mid-robot.
  EXPECT_EQ(model.chain("upper", "slider").joint_names(), (std::vector<std::string>{"elbow", "slide"}));
}

TEST(UrdfChain, UnreadableFileIsNamed) {
  const std::string message = error_of([] { (void)RobotModel::from_file("/nonexistent/robot.urdf"); });
  EXPECT_NE(message.find("cannot read URDF /nonexistent/robot.urdf"), std::string::npos) << message;
}

TEST(UrdfChain, InvalidXmlIsReportedWithTheSource) {
  const std::string message = error_of([] { (void)RobotModel::from_string("<robot name='x'><link", "bad.urdf"); });
  EXPECT_NE(message.find("bad.urdf: not a valid URDF"), std::string::npos) << message;
}

TEST(UrdfChain, UnknownLinkIsNamed) {
  const std::string message = error_of([] { (void)testing::baxter().chain("base", "left_flipper"); });
  EXPECT_NE(message.find("no link named 'left_flipper'"), std::string::npos) << message;
}

TEST(UrdfChain, LinksOnDifferentBranchesHaveNoChain) {
  const std::string message = error_of([] { (void)testing::baxter().chain("left_hand", "right_hand"); });
  EXPECT_NE(message.find("no chain from 'left_hand' to 'right_hand'"), std::string::npos) << message;
  const std::string reversed = error_of([] { (void)testing::baxter().chain("left_gripper", "base"); });
  EXPECT_NE(reversed.find("is not an ancestor of 'base'"), std::string::npos) << reversed;
}

TEST(UrdfChain, ChainWithoutMovingJointsIsRejected) {
  const RobotModel model = RobotModel::from_file(planar_arm_path());
  const std::string message = error_of([&] { (void)model.chain("mount", "camera"); });
  EXPECT_NE(message.find("has no moving joint"), std::string::npos) << message;
  EXPECT_TRUE(model.pose_at_zero("world", "camera").translation().isApprox(Eigen::Vector3d(0.1, 0, 0.7)));
}

TEST(UrdfChain, FloatingJointIsUnsupported) {
  const std::string urdf = R"(<robot name="f"><link name="a"/><link name="b"/>
      <joint name="free" type="floating"><parent link="a"/><child link="b"/></joint></robot>)";
  const std::string message = error_of([&] { (void)RobotModel::from_string(urdf, "f.urdf").chain("a", "b"); });
  EXPECT_NE(message.find("joint 'free' on the chain is floating"), std::string::npos) << message;
}

TEST(UrdfChain, MimicJointIsUnsupported) {
  const std::string urdf = R"(<robot name="m"><link name="a"/><link name="b"/><link name="c"/>
      <joint name="j1" type="continuous"><parent link="a"/><child link="b"/></joint>
      <joint name="j2" type="continuous"><parent link="b"/><child link="c"/><mimic joint="j1"/></joint></robot>)";
  const std::string message = error_of([&] { (void)RobotModel::from_string(urdf, "m.urdf").chain("a", "c"); });
  EXPECT_NE(message.find("mimics 'j1'"), std::string::npos) << message;
}

}  // namespace
}  // namespace artiplan::robot
