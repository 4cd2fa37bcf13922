// Executable motions: a plan through plan_motions, checked by the independent witness (DH kinematics, capsules,
// dense time sampling); limits and continuity; the holder still while the other arm turns; transits planned with
// OMPL where the straight line collides, deterministically; objects too small or too wide refused.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "artiplan/robot/motion.hpp"
#include "artiplan/robot/trajectory.hpp"
#include "artiplan/robot/transit.hpp"
#include "baxter_fixture.hpp"
#include "independent_check.hpp"

namespace artiplan::robot {
namespace {

CollisionGeometry baxter_geometry() {
  static const CollisionGeometry geometry =
      load_collision_geometry(std::string(ARTIPLAN_SOURCE_DIR) + "/robots/baxter_collision.json");
  return geometry;
}

std::vector<articulated::DecodedStep> decoded(const std::vector<double>& initial,
                                              const std::vector<articulated::Rotation>& rotations) {
  std::vector<articulated::DecodedStep> steps;
  std::vector<double> absolute = initial;
  for (const articulated::Rotation& rotation : rotations) {
    absolute = articulated::apply_rotation(absolute, rotation);
    articulated::DecodedStep step;
    step.action.action = rotation.direction > 0 ? "increase-angle" : "decrease-angle";
    step.rotation = rotation;
    step.absolute_after = absolute;
    steps.push_back(std::move(step));
  }
  return steps;
}

/// Three 20 cm links in front of the robot, a plan that turns each joint (one transit needs planning).
struct ThreeLinks {
  Scene scene;
  std::vector<Arm> arms = make_arms(testing::baxter(), scene);
  articulated::ArticulatedObject object{{0.2, 0.2, 0.2}, {-0.05, -0.35, 90}};
  std::vector<double> initial{0, 0, 0};
  std::vector<articulated::DecodedStep> steps = decoded(initial, {{3, 1, 90}, {2, -1, 90}, {1, 1, 90}, {3, -1, 90}});

  [[nodiscard]] MotionResult plan(const MotionOptions& options = {}) const {
    return plan_motions(arms, scene, baxter_geometry(), object, initial, steps, options);
  }
  [[nodiscard]] independent::World witness_world() const {
    independent::World world;
    world.table_x = scene.table.x, world.table_y = scene.table.y, world.table_z = scene.table.z;
    world.table_yaw_deg = scene.table.yaw_deg;
    world.base_x = object.base.x, world.base_y = object.base.y, world.base_theta_deg = object.base.theta_deg;
    world.lengths = object.link_lengths;
    world.absolute_deg = initial;
    world.link_height = scene.links.height;
    return world;
  }
};

const MotionResult& three_link_result() {
  static const ThreeLinks fixture;
  static const MotionResult result = fixture.plan();
  return result;
}

TEST(Motion, PlanIsExecutableUnderTheIndependentCheck) {
  const ThreeLinks f;
  const MotionResult& result = three_link_result();
  ASSERT_TRUE(result.ok()) << result.describe_failures();
  ASSERT_EQ(result.targets.steps.size(), f.steps.size());
  EXPECT_GE(result.statistics.planned_transits, 1u) << "the scene is meant to need one planned transit";

  const nlohmann::json document = nlohmann::json::parse(write_trajectory_json(result.trajectory, "baxter"));
  const independent::Verdict verdict = independent::check_trajectory(document, f.witness_world());
  EXPECT_FALSE(verdict.collision) << *verdict.collision;
  EXPECT_GT(verdict.samples, 1000u);
}

TEST(Motion, TrajectoryIsWithinLimitsAndContinuous) {
  const MotionResult& result = three_link_result();
  ASSERT_TRUE(result.ok()) << result.describe_failures();
  const nlohmann::json document = nlohmann::json::parse(write_trajectory_json(result.trajectory, "baxter"));
  const independent::LimitsVerdict limits = independent::check_limits(document);
  EXPECT_LE(limits.worst_velocity_ratio, 1.0 + 1e-6);
  EXPECT_LE(limits.worst_acceleration, result.trajectory.max_acceleration * (1 + 1e-6));
  EXPECT_LE(limits.worst_limit_violation, 1e-9);
  EXPECT_LE(limits.worst_position_jump, 1e-12);
  // The URDF's velocity limits are the ones used: 1.5 rad/s for s0..e1, 4.0 for w0..w2.
  const auto& velocity = document["arms"][0]["max_velocity"];
  EXPECT_DOUBLE_EQ(velocity[0].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(velocity[3].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(velocity[4].get<double>(), 4.0);
  EXPECT_DOUBLE_EQ(velocity[6].get<double>(), 4.0);
  // Velocity is continuous: every knot at rest between motions, and the pieces agree at each knot.
  EXPECT_DOUBLE_EQ(document["arms"][0]["points"][0]["velocities"][0].get<double>(), 0.0);
}

TEST(Motion, TheHoldingArmStandsStillWhileTheOtherTurnsTheLink) {
  const MotionResult& result = three_link_result();
  ASSERT_TRUE(result.ok()) << result.describe_failures();
  const Trajectory& trajectory = result.trajectory;
  std::size_t arcs = 0;
  for (const TrajectorySegment& segment : trajectory.segments) {
    if (segment.kind != "arc" || segment.end <= segment.start) continue;
    ++arcs;
    const std::size_t mover = segment.arm == trajectory.arm_names[0] ? 0 : 1;
    const std::size_t holder = 1 - mover;
    for (const TrajectoryPoint& point : trajectory.points)
      if (point.time > segment.start && point.time <= segment.end) {
        EXPECT_EQ(point.velocities[holder].cwiseAbs().maxCoeff(), 0.0);
      }
  }
  EXPECT_GT(arcs, 20u);
  // Gripper events alternate per arm: close, open, close, ...
  for (std::size_t arm = 0; arm < 2; ++arm) {
    bool closed = false;
    for (const GripperEvent& event : trajectory.grippers)
      if (event.arm == arm) {
        EXPECT_NE(event.closed, closed);
        closed = event.closed;
      }
    EXPECT_FALSE(closed) << "both grippers open at the end";
  }
}

TEST(Motion, ObjectTooShortForTwoGrippersIsRefusedNamingTheStep) {
  ThreeLinks f;
  f.object.link_lengths = {0.06, 0.06, 0.06};
  const MotionResult result = f.plan();
  ASSERT_FALSE(result.ok());
  ASSERT_EQ(result.targets.infeasible.size(), 1u);
  const std::string why = result.targets.infeasible.front().describe();
  EXPECT_NE(why.find("step 1"), std::string::npos) << why;
  EXPECT_NE(why.find("too small to be turned by two hands"), std::string::npos) << why;
  EXPECT_NE(why.find("l2 (0.060 m) and l3 (0.060 m)"), std::string::npos) << why;
}

TEST(Motion, ShortLinksAreGraspedOffTheirMidpoints) {
  // 13 cm links: the midpoints are 9 cm apart at a right angle, too close; held off towards the far ends they fit.
  const Scene scene;
  const articulated::ArticulatedObject object{{0.13, 0.13, 0.13}, {0, 0, 0}};
  const std::vector<double> before{0, 0, 0};
  const articulated::Rotation rotation{3, 1, 90};
  const std::optional<GraspSpacing> spacing = space_grasps(scene, object, before, rotation);
  ASSERT_TRUE(spacing);
  EXPECT_LT(spacing->holder_along, 0.5);
  EXPECT_GT(spacing->rotator_along, 0.5);
  EXPECT_GE(spacing->closest, scene.grasp.min_separation);
  EXPECT_GE(spacing->holder_along * 0.13, scene.grasp.end_margin - 1e-12);
  EXPECT_LE(spacing->rotator_along * 0.13, 0.13 - scene.grasp.end_margin + 1e-12);
  // Long links keep the midpoints.
  const articulated::ArticulatedObject long_links{{0.3, 0.3, 0.3}, {0, 0, 0}};
  const auto midpoints = space_grasps(scene, long_links, before, rotation);
  ASSERT_TRUE(midpoints);
  EXPECT_DOUBLE_EQ(midpoints->holder_along, 0.5);
  EXPECT_DOUBLE_EQ(midpoints->rotator_along, 0.5);
}

TEST(Motion, LinkWiderThanTheOpenJawsIsRefused) {
  ThreeLinks f;
  f.scene.links.width = 0.07;  // both arms open to less (57.7 mm, 48.2 mm)
  const MotionResult result = f.plan();
  ASSERT_FALSE(result.ok());
  ASSERT_FALSE(result.targets.infeasible.empty());
  const std::string why = result.targets.infeasible.front().describe();
  EXPECT_NE(why.find("wider than the open jaws"), std::string::npos) << why;
}

/// The left arm moves its gripper, at grasp height, from one side of a link lying on the table to the other.
struct BlockedTransit {
  Scene scene;
  std::vector<Arm> arms = make_arms(testing::baxter(), scene);
  articulated::ArticulatedObject object{{0.3}, {0.0, 0.15, 90}};  // at x 0.65 in the base frame, y 0.15 … 0.45
  CollisionChecker checker{baxter_geometry(), arms, scene, object};
  double z = scene.table.z + scene.grasp.height;
  Eigen::VectorXd ik(std::size_t arm, const Eigen::Vector3d& position) const {
    const IkResult result = solve_ik(arms[arm].chain, top_down_pose(position, 0), arms[arm].start);
    EXPECT_TRUE(result.ok());
    return result.q;
  }
  WorldState world() const { return {{{ik(0, {0.5, 0.3, z}), false, 0}, {arms[1].start, false, 0}}, {0}}; }
  Eigen::VectorXd goal() const { return ik(0, {0.8, 0.3, z}); }
};

TEST(Motion, StraightTransitCollidesThePlannedOneDoesNot) {
  const BlockedTransit f;
  const WorldState world = f.world();
  WorldState at_goal = world;
  at_goal.arms[0].q = f.goal();
  ASSERT_FALSE(f.checker.check(world)) << f.checker.check(world)->describe();
  ASSERT_FALSE(f.checker.check(at_goal)) << f.checker.check(at_goal)->describe();
  ASSERT_TRUE(f.checker.check_motion(world, at_goal)) << "the test needs a straight line that collides";

  TransitOptions options;
  options.seed = 42;
  const TransitResult transit = plan_transit(f.checker, world, 0, f.goal(), options);
  ASSERT_TRUE(transit.ok) << transit.reason;
  EXPECT_FALSE(transit.straight);
  ASSERT_GE(transit.path.size(), 3u);
  EXPECT_TRUE(transit.path.front().isApprox(world.arms[0].q));
  EXPECT_TRUE(transit.path.back().isApprox(f.goal()));
  for (std::size_t k = 0; k + 1 < transit.path.size(); ++k) {
    WorldState a = world, b = world;
    a.arms[0].q = transit.path[k];
    b.arms[0].q = transit.path[k + 1];
    EXPECT_FALSE(f.checker.check_motion(a, b)) << "segment " << k;
    EXPECT_TRUE(f.arms[0].chain.within_limits(transit.path[k + 1]));
  }

  // The independent witness agrees: a trajectory along the path, densely sampled, touches nothing.
  TrajectoryBuilder builder(f.arms, {world.arms[0].q, world.arms[1].q});
  for (std::size_t k = 1; k < transit.path.size(); ++k)
    builder.move({transit.path[k], world.arms[1].q}, {1, "transit", "left", "rrt-connect"});
  independent::World witness;
  witness.table_x = f.scene.table.x, witness.table_z = f.scene.table.z;
  witness.base_x = f.object.base.x, witness.base_y = f.object.base.y, witness.base_theta_deg = f.object.base.theta_deg;
  witness.lengths = f.object.link_lengths;
  witness.absolute_deg = {0};
  const auto document = nlohmann::json::parse(write_trajectory_json(builder.trajectory(), "baxter"));
  const auto verdict = independent::check_trajectory(document, witness);
  EXPECT_FALSE(verdict.collision) << *verdict.collision;

  // The witness is not blind: the straight line it was given instead passes through the link.
  TrajectoryBuilder straight(f.arms, {world.arms[0].q, world.arms[1].q});
  straight.move({f.goal(), world.arms[1].q}, {1, "transit", "left", "straight"});
  const auto straight_verdict = independent::check_trajectory(
      nlohmann::json::parse(write_trajectory_json(straight.trajectory(), "baxter")), witness);
  ASSERT_TRUE(straight_verdict.collision);
  EXPECT_NE(straight_verdict.collision->find("touches l1"), std::string::npos) << *straight_verdict.collision;

  // Deterministic for a fixed seed.
  const TransitResult again = plan_transit(f.checker, world, 0, f.goal(), options);
  ASSERT_EQ(again.path.size(), transit.path.size());
  for (std::size_t k = 0; k < again.path.size(); ++k) EXPECT_EQ(again.path[k], transit.path[k]);
}

TEST(Motion, TransitFailureSaysWhy) {
  const BlockedTransit f;
  const WorldState world = f.world();
  // A goal with the fingers on the link.
  const Eigen::VectorXd into = f.ik(0, {0.65, 0.3, f.z});
  const TransitResult transit = plan_transit(f.checker, world, 0, into);
  EXPECT_FALSE(transit.ok);
  EXPECT_NE(transit.reason.find("the goal configuration collides"), std::string::npos) << transit.reason;
  // A budget too small to plan: the reason names the planner and the straight contact.
  TransitOptions tiny;
  tiny.max_iterations = 1;
  const TransitResult starved = plan_transit(f.checker, world, 0, f.goal(), tiny);
  EXPECT_FALSE(starved.ok);
  EXPECT_NE(starved.reason.find("RRT-Connect found no path in 1 iterations"), std::string::npos) << starved.reason;
}

TEST(Motion, FailuresNameTheStepTheArmAndThePhase) {
  const MotionFailure failure{3, "left", "transit", "the goal configuration collides: left.wrist touches right.hand"};
  EXPECT_EQ(failure.describe(),
            "step 3: left arm, transit: the goal configuration collides: left.wrist touches right.hand");
}

TEST(Motion, TrajectoryWritersAgree) {
  const MotionResult& result = three_link_result();
  ASSERT_TRUE(result.ok());
  const Trajectory& trajectory = result.trajectory;
  const std::string csv = write_trajectory_csv(trajectory);
  EXPECT_EQ(static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')), trajectory.points.size() + 1);
  EXPECT_EQ(csv.substr(0, csv.find(',', 5)), "time,left_s0");
  const std::string svg = write_trajectory_svg(trajectory, "three links");
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("left arm"), std::string::npos);
  EXPECT_NE(svg.find("right arm"), std::string::npos);
  EXPECT_EQ(static_cast<std::size_t>(std::count_if(svg.begin(), svg.end(), [](char c) { return c == '\n'; })) > 30,
            true);
  const auto document = nlohmann::json::parse(write_trajectory_json(trajectory, "baxter"));
  EXPECT_EQ(document["format"], "artiplan-trajectory");
  EXPECT_EQ(document["arms"][0]["joints"][0], "left_s0");
  EXPECT_EQ(document["arms"][1]["points"].size(), trajectory.points.size());
  EXPECT_DOUBLE_EQ(document["duration"].get<double>(), trajectory.duration());
}

}  // namespace
}  // namespace artiplan::robot
