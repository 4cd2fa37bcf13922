// The planner asks the arms: on generated scenes every plan found under the arm pruner is executed by plan_motions
// as it is, and the independent witness sees no contact in its trajectory; a rotation the arms cannot make keeps
// the search away from the configuration it leads to.
#include <gtest/gtest.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <random>

#include "../robot/independent_check.hpp"
#include "artiplan/articulated/codec.hpp"
#include "artiplan/articulated/decoding.hpp"
#include "artiplan/articulated/encoding.hpp"
#include "artiplan/pddl/parser.hpp"
#include "artiplan/pipeline/arm_pruner.hpp"
#include "artiplan/pipeline/collision.hpp"
#include "artiplan/planner.hpp"
#include "artiplan/robot/motion.hpp"
#include "artiplan/robot/urdf.hpp"

namespace artiplan::pipeline {
namespace {

struct Robot {
  robot::Scene scene;  // the default: the table frame 0.65 m ahead of Baxter
  std::vector<robot::Arm> arms =
      robot::make_arms(robot::RobotModel::from_file(std::string(ARTIPLAN_SOURCE_DIR) + "/robots/baxter.urdf"), scene);
  robot::CollisionGeometry geometry =
      robot::load_collision_geometry(std::string(ARTIPLAN_SOURCE_DIR) + "/robots/baxter_collision.json");
  pddl::Domain domain = pddl::load_domain(std::string(ARTIPLAN_SOURCE_DIR) + "/domains/" +
                                          articulated::domain_path(articulated::Model::conditional));
};
const Robot& baxter() {
  static const Robot robot;
  return robot;
}

// Three 20 cm links, j1 0.4 m ahead of the robot and centred, kept on the table 0.2-0.9 m ahead, ±0.6 m.
const articulated::ArticulatedObject kObject{{0.2, 0.2, 0.2}, {-0.25, -0.05, 0}};
constexpr double kMinX = -0.45, kMaxX = 0.25, kMinY = -0.6, kMaxY = 0.6;

bool lies_flat(const std::vector<double>& absolute) {
  if (self_colliding(kObject, absolute, 0.02)) return false;
  for (const articulated::Point2& p : articulated::chain_points(kObject, absolute))
    if (p.x < kMinX || p.x > kMaxX || p.y < kMinY || p.y > kMaxY) return false;
  return true;
}

std::vector<double> degrees(const std::vector<int>& steps) {
  std::vector<double> result;
  for (int k : steps) result.push_back(90.0 * k);
  return result;
}

TEST(ArmPruner, EveryPlanOfGeneratedScenesIsExecutedWithoutCollisions) {
  const Robot& robot = baxter();
  auto test = std::make_shared<robot::RotationTest>(robot.arms, robot.scene, robot.geometry, kObject);
  std::mt19937_64 random(3);
  std::size_t solved = 0;
  for (std::size_t made = 0; made < 3;) {
    std::vector<int> initial, goal;
    for (int j = 0; j < 3; ++j) {
      initial.push_back(static_cast<int>(random() % 4));
      goal.push_back(static_cast<int>(random() % 4));
    }
    if (initial == goal || !lies_flat(degrees(initial)) || !lies_flat(degrees(goal))) continue;
    ++made;
    const articulated::Codec codec(articulated::Model::conditional, 3, 90);
    Planner planner = Planner::from_ast(robot.domain, codec.problem("generated", initial, goal));
    ASSERT_TRUE(planner.ground().ok());
    const articulated::Codec::Binding binding = codec.bind(planner.task());
    search::SearchOptions options;
    // Generous: what is tested is the answer, and a sanitizer build on a loaded machine is many times slower.
    options.limits.time_seconds = 300;
    options.pruner = arm_pruner(binding, test, 90, initial, lies_flat);
    const Outcome outcome = planner.solve(options);
    if (!outcome.solved()) {
      EXPECT_EQ(outcome.code, Code::unsolvable) << outcome.message;  // a proof that the arms cannot do it
      continue;
    }
    ++solved;
    ASSERT_TRUE(planner.validate(outcome.plan).valid);
    const std::vector<articulated::DecodedStep> steps =
        articulated::decode_plan(codec.decoded(initial, goal), outcome.plan);
    const robot::MotionResult motions =
        robot::plan_motions(robot.arms, robot.scene, robot.geometry, kObject, degrees(initial), steps);
    ASSERT_TRUE(motions.ok()) << motions.describe_failures();

    robot::independent::World world;
    world.table_x = robot.scene.table.x, world.table_y = robot.scene.table.y, world.table_z = robot.scene.table.z;
    world.base_x = kObject.base.x, world.base_y = kObject.base.y, world.base_theta_deg = kObject.base.theta_deg;
    world.lengths = kObject.link_lengths;
    world.absolute_deg = degrees(initial);
    const robot::independent::Verdict verdict = robot::independent::check_trajectory(
        nlohmann::json::parse(robot::write_trajectory_json(motions.trajectory, "baxter")), world);
    EXPECT_FALSE(verdict.collision) << *verdict.collision;
  }
  EXPECT_GE(solved, 2u);
}

TEST(ArmPruner, ARotationTheArmsCannotMakeIsNotPlanned) {
  // Out of both arms' reach the first rotation is refused, so no plan exists under the pruner, while the object
  // alone could be turned in one step.
  const Robot& robot = baxter();
  robot::Scene far = robot.scene;
  far.object_base = articulated::Pose2{1.2, 0, 90};
  auto test = std::make_shared<robot::RotationTest>(robot.arms, far, robot.geometry, kObject);
  const articulated::Codec codec(articulated::Model::conditional, 3, 90);
  Planner planner = Planner::from_ast(robot.domain, codec.problem("far", {1, 1, 1}, {1, 1, 2}));
  ASSERT_TRUE(planner.ground().ok());
  const articulated::Codec::Binding binding = codec.bind(planner.task());
  search::SearchOptions options;
  options.engine = "astar";
  options.pruner = arm_pruner(binding, test, 90, {1, 1, 1}, {});
  const Outcome outcome = planner.solve(options);
  EXPECT_EQ(outcome.code, Code::unsolvable);
  EXPECT_GT(test->statistics().not_executable, 0u);
  options.pruner = {};
  EXPECT_EQ(planner.solve(options).plan.size(), 1u);
}

}  // namespace
}  // namespace artiplan::pipeline
