// The rotation test the planner's arm pruner asks: can the arms execute this rotation from this configuration?
#include <gtest/gtest.h>

#include "artiplan/robot/rotation_test.hpp"
#include "baxter_fixture.hpp"

namespace artiplan::robot {
namespace {

const CollisionGeometry& geometry() {
  static const CollisionGeometry g =
      load_collision_geometry(std::string(ARTIPLAN_SOURCE_DIR) + "/robots/baxter_collision.json");
  return g;
}

const articulated::ArticulatedObject kThreeLinks{{0.2, 0.2, 0.2}, {-0.05, -0.35, 90}};

TEST(RotationTest, ARotationInFrontIsExecutableAndItsLinkPosesAreCached) {
  const Scene scene;
  RotationTest test(make_arms(testing::baxter(), scene), scene, geometry(), kThreeLinks);
  EXPECT_TRUE(test({0, 0, 0}, {2, 1, 90}));
  EXPECT_EQ(test.statistics().link_poses, 1u);
  EXPECT_TRUE(test({0, 0, 0}, {2, 1, 90}));
  EXPECT_TRUE(test({360, 0, -360}, {2, 1, 90}));  // the same configuration
  EXPECT_EQ(test.statistics().cached, 2u);
  // l1 and l2 lie as before, only l3 differs: the arms' candidates are reused, the collisions checked anew.
  (void)test({0, 0, 90}, {2, 1, 90});
  EXPECT_EQ(test.statistics().link_poses, 1u);
  EXPECT_EQ(test.statistics().cached, 2u);
}

TEST(RotationTest, AnObjectOutOfReachIsRefusedWithTheReason) {
  Scene scene;
  scene.object_base = articulated::Pose2{1.2, 0, 0};  // 1.85 m ahead of the robot
  RotationTest test(make_arms(testing::baxter(), scene), scene, geometry(), kThreeLinks);
  const std::optional<std::string> why = test.why_not({0, 0, 0}, {2, 1, 90});
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("out of reach"), std::string::npos) << *why;
  EXPECT_EQ(test.statistics().not_executable, 1u);
}

TEST(RotationTest, LinksTooShortForTwoGrippersAreRefused) {
  const Scene scene;
  const articulated::ArticulatedObject small{{0.06, 0.06, 0.06}, {-0.05, -0.1, 90}};
  RotationTest test(make_arms(testing::baxter(), scene), scene, geometry(), small);
  const std::optional<std::string> why = test.why_not({0, 0, 0}, {2, 1, 90});
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("too small to be turned by two hands"), std::string::npos) << *why;
}

TEST(RotationTest, AJointBeyondTheObjectIsAnError) {
  const Scene scene;
  RotationTest test(make_arms(testing::baxter(), scene), scene, geometry(), kThreeLinks);
  EXPECT_THROW((void)test({0, 0, 0}, {4, 1, 90}), std::invalid_argument);
}

}  // namespace
}  // namespace artiplan::robot
