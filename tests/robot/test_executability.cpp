// The executability test the planner's pruner asks: can every joint be turned in a configuration?
#include <gtest/gtest.h>

#include "artiplan/robot/executability.hpp"
#include "baxter_fixture.hpp"

namespace artiplan::robot {
namespace {

const CollisionGeometry& geometry() {
  static const CollisionGeometry g =
      load_collision_geometry(std::string(ARTIPLAN_SOURCE_DIR) + "/robots/baxter_collision.json");
  return g;
}

TEST(Executability, ReachableConfigurationIsAcceptedAndCached) {
  const Scene scene;
  ExecutabilityTest test(make_arms(testing::baxter(), scene), scene, geometry(),
                         articulated::ArticulatedObject{{0.2, 0.2, 0.2}, {-0.05, -0.35, 90}});
  EXPECT_TRUE(test({0, 0, 0}));
  const std::uint64_t solves = test.statistics().ik_solves;
  EXPECT_GT(solves, 0u);
  EXPECT_TRUE(test({0, 0, 0}));
  EXPECT_TRUE(test({360, 0, -360}));  // the same configuration
  EXPECT_EQ(test.statistics().cached, 2u);
  EXPECT_EQ(test.statistics().ik_solves, solves);
  // Another configuration shares l1's pose with the first: only the new link poses are solved.
  EXPECT_TRUE(test({0, 0, 90}));
  EXPECT_LT(test.statistics().ik_solves - solves, solves);
}

TEST(Executability, OutOfReachAndTooSmallAreRejectedWithTheJoint) {
  Scene far;
  far.table.x = 1.6;
  ExecutabilityTest out_of_reach(make_arms(testing::baxter(), far), far, geometry(),
                                 articulated::ArticulatedObject{{0.2, 0.2, 0.2}, {-0.05, -0.35, 90}});
  EXPECT_FALSE(out_of_reach({0, 0, 0}));
  EXPECT_EQ(out_of_reach.blocked_joint({0, 0, 0}), 1u);

  const Scene scene;
  ExecutabilityTest small(make_arms(testing::baxter(), scene), scene, geometry(),
                          articulated::ArticulatedObject{{0.06, 0.06, 0.06}, {-0.05, -0.1, 90}});
  EXPECT_EQ(small.blocked_joint({0, 0, 0}), 2u) << "j1 is turned by one hand; j2 needs two on 6 cm links";
  EXPECT_EQ(small.statistics().rejected, 1u);
}

TEST(Executability, FoldedLinksLeaveNoRoomForTwoGrippers) {
  // l2 folded back beside l1: however far apart on their links, the two grasps stay closer than two grippers need.
  const Scene scene;
  ExecutabilityTest test(make_arms(testing::baxter(), scene), scene, geometry(),
                         articulated::ArticulatedObject{{0.2, 0.2}, {-0.05, -0.1, 90}});
  EXPECT_TRUE(test({0, 0}));
  EXPECT_FALSE(test({0, 170}));
}

}  // namespace
}  // namespace artiplan::robot
