// The FCL collision model: the geometry file, the pairs checked, the grasped-link exemption, segment sampling.
#include <gtest/gtest.h>

#include "artiplan/robot/collision.hpp"
#include "artiplan/robot/ik.hpp"
#include "artiplan/robot/urdf.hpp"
#include "baxter_fixture.hpp"

namespace artiplan::robot {
namespace {

std::string geometry_path() {
  return std::string(ARTIPLAN_SOURCE_DIR) + "/robots/baxter_collision.json";
}

struct CollisionFixture {
  Scene scene;
  std::vector<Arm> arms = make_arms(testing::baxter(), scene);
  CollisionGeometry geometry = load_collision_geometry(geometry_path());
  articulated::ArticulatedObject object{{0.2, 0.2, 0.2}, {-0.1, -0.3, 90}};  // along +y, x 0.55 in base
  CollisionChecker checker{geometry, arms, scene, object};

  WorldState at_start() const { return {{{arms[0].start, false, 0}, {arms[1].start, false, 0}}, {0, 0, 0}}; }
  /// IK for a top-down gripper at `position` (base frame), yaw `yaw_deg`.
  Eigen::VectorXd reach(std::size_t arm, const Eigen::Vector3d& position, double yaw_deg) const {
    const IkResult result = solve_ik(arms[arm].chain, top_down_pose(position, yaw_deg), arms[arm].start);
    EXPECT_TRUE(result.ok()) << "no IK for " << position.transpose();
    return result.q;
  }
};

TEST(Collision, GeometryFileMatchesTheScenesJaws) {
  const CollisionFixture f;
  EXPECT_EQ(f.geometry.robot, "baxter");
  // The pad gap implied by the fingertip shapes (inner face = centre − half thickness, open adds the travel)
  // is the jaw range the scene uses for the grasp check.
  for (const Arm& arm : f.arms) {
    const CollisionShape& tip = f.geometry.fingertips.at(arm.name).front();
    const double half = tip.kind == CollisionShape::Kind::box ? tip.size.y() / 2 : tip.size.x();
    const double inner = tip.offset.translation().y() - half;
    EXPECT_NEAR(2 * inner, arm.jaw_closed, 1e-6) << arm.name;
    EXPECT_NEAR(2 * (inner + f.geometry.finger_travel), arm.jaw_open, 1e-6) << arm.name;
  }
}

TEST(Collision, BadGeometryIsALocatedError) {
  const auto error_of = [](const std::string& text) {
    try {
      (void)parse_collision_geometry(text, "g.json");
    } catch (const RobotModelError& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of("{").find("g.json: not valid JSON"), std::string::npos);
  EXPECT_NE(error_of(R"({"format": "x", "version": 1, "arm": []})").find("format"), std::string::npos);
  EXPECT_NE(error_of(R"({"format": "artiplan-collision", "version": 1, "arm": [{"name": "a", "frame": "s0"}]})")
                .find("arm[0] (a): needs exactly one of box, cylinder, sphere"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"format": "artiplan-collision", "version": 1,
                         "arm": [{"name": "a", "frame": "s0", "box": [1, -1, 1]}]})")
                .find("arm[0] (a).box: sizes must be positive"),
            std::string::npos);
  EXPECT_NE(
      error_of(R"({"format": "artiplan-collision", "version": 1, "arm": [], "colour": 1})").find("colour: unknown"),
      std::string::npos);
  // A frame that is not on the chain is found when the checker is built.
  CollisionFixture f;
  CollisionGeometry bad = f.geometry;
  bad.arm.front().frame = "elbow";
  EXPECT_THROW(CollisionChecker(bad, f.arms, f.scene, f.object), RobotModelError);
}

TEST(Collision, StartPoseIsFreeAndEachPairClassIsChecked) {
  CollisionFixture f;
  EXPECT_FALSE(f.checker.check(f.at_start()));

  // Arm–arm: both grippers at the same spot above the table.
  WorldState state = f.at_start();
  const Eigen::Vector3d above(0.6, 0.0, 0.05);
  state.arms[0].q = f.reach(0, above, 0);
  state.arms[1].q = f.reach(1, above + Eigen::Vector3d(0, -0.03, 0), 0);
  auto contact = f.checker.check(state);
  ASSERT_TRUE(contact);
  EXPECT_EQ(contact->first.substr(0, 5), "left.");
  EXPECT_EQ(contact->second.substr(0, 6), "right.");

  // Arm–table: the gripper's endpoint 2 cm into the top (far from the object).
  state = f.at_start();
  state.arms[0].q = f.reach(0, Eigen::Vector3d(0.75, 0.35, f.scene.table.z - 0.02), 0);
  contact = f.checker.check(state);
  ASSERT_TRUE(contact);
  EXPECT_EQ(contact->second, "table");

  // Arm–object: the open gripper across l2 (jaw perpendicular to the link) at grasp height.
  state = f.at_start();
  const Eigen::Vector3d l2_middle(f.scene.table.x - 0.1, -0.3 + 0.3, f.scene.table.z + f.scene.grasp.height);
  state.arms[0].q = f.reach(0, l2_middle, 0);  // tool x along base x: across the link, which runs along y
  contact = f.checker.check(state);
  ASSERT_TRUE(contact);
  EXPECT_EQ(contact->second, "l2");
}

TEST(Collision, OnlyTheFingersClosedOnTheGraspedLinkAreExempt) {
  CollisionFixture f;
  WorldState state = f.at_start();
  // Along l2 (heading 90° in the base frame too), at grasp height: the jaws close on the link.
  const Eigen::Vector3d l2_middle(f.scene.table.x - 0.1, 0.0, f.scene.table.z + f.scene.grasp.height);
  state.arms[0].q = f.reach(0, l2_middle, 90);
  state.arms[0].closed = false;
  EXPECT_FALSE(f.checker.check(state)) << "open jaws straddle the 4 cm link";
  state.arms[0].closed = true;
  const auto unexempt = f.checker.check(state);
  ASSERT_TRUE(unexempt) << "closed fingers overlap the link when it is not marked grasped";
  EXPECT_EQ(unexempt->second, "l2");
  state.arms[0].grasped_link = 2;
  EXPECT_FALSE(f.checker.check(state));
  // The exemption is for l2 only: the same grasp pushed down into the table still collides.
  state.arms[0].q = f.reach(0, l2_middle - Eigen::Vector3d(0, 0, 0.03), 90);
  const auto low = f.checker.check(state);
  ASSERT_TRUE(low);
  EXPECT_EQ(low->second, "table");
}

TEST(Collision, SegmentsAreSampledFinelyEnoughToFindAContactBetweenFreeEnds) {
  CollisionFixture f;
  // The left gripper sweeps from one side of l2 to the other at grasp height, both ends clear of the link.
  WorldState from = f.at_start(), to = f.at_start();
  const double z = f.scene.table.z + f.scene.grasp.height;
  from.arms[0].q = f.reach(0, Eigen::Vector3d(f.scene.table.x - 0.25, 0.0, z), 0);
  to.arms[0].q = f.reach(0, Eigen::Vector3d(f.scene.table.x + 0.05, 0.0, z), 0);
  ASSERT_FALSE(f.checker.check(from));
  ASSERT_FALSE(f.checker.check(to));
  double fraction = -1;
  const auto contact = f.checker.check_motion(from, to, &fraction);
  ASSERT_TRUE(contact);
  EXPECT_GT(fraction, 0.0);
  EXPECT_LT(fraction, 1.0);
  // The sample count follows the bound: a longer sweep gets more samples.
  EXPECT_GT(f.checker.samples_for(from, to), 10u);
  EXPECT_EQ(f.checker.samples_for(from, from), 2u);
}

}  // namespace
}  // namespace artiplan::robot

namespace artiplan::robot {
namespace {

TEST(Collision, SelfCollisionWithinOneArmIsFoundAndTheNamedPosesAreFree) {
  // The SRDF's non-adjacent pairs of one arm are checked: among configurations spread over the limits some fold
  // the arm onto itself (the other arm parked, out of reach of it), while the untuck and neutral poses are free.
  CollisionFixture f;
  EXPECT_EQ(f.geometry.self_enabled.size(), 35u);
  const WorldState free{{{f.arms[0].park, false, 0}, {f.arms[1].park, false, 0}}, {0, 0, 0}};
  EXPECT_FALSE(f.checker.check(free));
  EXPECT_FALSE(f.checker.check(f.at_start()));
  std::size_t within_one_arm = 0;
  for (const Eigen::VectorXd& q : spread_configurations(f.arms[0].chain, 400, 5)) {
    WorldState state = free;
    state.arms[0].q = q;
    const std::optional<Contact> contact = f.checker.check(state);
    if (contact && contact->first.rfind("left.", 0) == 0 && contact->second.rfind("left.", 0) == 0) ++within_one_arm;
  }
  EXPECT_GT(within_one_arm, 0u);
}

TEST(Collision, ASelfPairNamingAnUnknownShapeIsAnError) {
  CollisionFixture f;
  CollisionGeometry geometry = f.geometry;
  geometry.self_enabled.emplace_back("hand", "elbow_pad");
  EXPECT_THROW(CollisionChecker(geometry, f.arms, f.scene, f.object), RobotModelError);
}

}  // namespace
}  // namespace artiplan::robot
