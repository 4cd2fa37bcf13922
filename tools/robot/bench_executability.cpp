// Plans with and without the arm pruner (pipeline::arm_pruner: every rotation checked by robot::RotationTest) and
// reports plan lengths, planning times and whether plan_motions can execute the plan; then the motion planning time
// per step and the collision checker's rate. Usage: bench_executability [SOURCE_DIR] (default: the source tree it
// was built from).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "artiplan/articulated/codec.hpp"
#include "artiplan/articulated/decoding.hpp"
#include "artiplan/articulated/encoding.hpp"
#include "artiplan/articulated/object_file.hpp"
#include "artiplan/pddl/parser.hpp"
#include "artiplan/pipeline/arm_pruner.hpp"
#include "artiplan/pipeline/collision.hpp"
#include "artiplan/planner.hpp"
#include "artiplan/robot/motion.hpp"
#include "artiplan/robot/rotation_test.hpp"
#include "artiplan/search/search.hpp"

namespace {

using namespace artiplan;
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

struct Case {
  std::string name;
  articulated::ArticulatedObject object;
  robot::Scene scene;
  std::vector<int> initial, goal;                       // absolute orientations in steps of 90°
  double min_x = 1, max_x = -1, min_y = 1, max_y = -1;  // the workspace (table frame), empty: anywhere
};

struct CaseOutcome {
  bool solved = false;
  std::size_t length = 0;
  double planning_seconds = 0;
  bool executable = false;
  double motion_seconds = 0;
  std::uint64_t rotations = 0, link_poses = 0;
  std::string why;
};

CaseOutcome run(const Case& c, const pddl::Domain& domain, const std::vector<robot::Arm>& arms,
                const robot::CollisionGeometry& geometry, bool ask_arms) {
  CaseOutcome outcome;
  const articulated::Codec codec(articulated::Model::conditional, c.object.num_links(), 90);
  Planner planner = Planner::from_ast(domain, codec.problem(c.name, c.initial, c.goal));
  if (const Outcome grounded = planner.ground(); !grounded.ok()) {
    outcome.why = "cannot ground: " + grounded.message;
    return outcome;
  }
  const articulated::Codec::Binding binding = codec.bind(planner.task());
  const auto lies_flat = [&c](const std::vector<double>& absolute) {
    if (pipeline::self_colliding(c.object, absolute, 0.02)) return false;
    if (c.min_x > c.max_x) return true;
    for (const articulated::Point2& p : articulated::chain_points(c.object, absolute))
      if (p.x < c.min_x || p.x > c.max_x || p.y < c.min_y || p.y > c.max_y) return false;
    return true;
  };
  auto test = std::make_shared<robot::RotationTest>(arms, c.scene, geometry, c.object);
  search::SearchOptions options;
  options.limits.time_seconds = 60;
  options.pruner = ask_arms ? pipeline::arm_pruner(binding, test, 90, c.initial, lies_flat)
                            : pipeline::configuration_pruner(binding, lies_flat);
  const auto started = Clock::now();
  const Outcome result = planner.solve(options);
  outcome.planning_seconds = seconds_since(started);
  outcome.rotations = test->statistics().rotations;
  outcome.link_poses = test->statistics().link_poses;
  if (!result.solved()) {
    outcome.why = std::string("no plan: ") + to_string(result.code);
    return outcome;
  }
  outcome.solved = true;
  outcome.length = result.plan.size();
  const articulated::DecodedProblem decoded = codec.decoded(c.initial, c.goal);
  const std::vector<articulated::DecodedStep> steps = articulated::decode_plan(decoded, result.plan);
  const auto motion_started = Clock::now();
  const robot::MotionResult motions =
      robot::plan_motions(arms, c.scene, geometry, c.object, decoded.initial_absolute, steps);
  outcome.motion_seconds = seconds_since(motion_started);
  outcome.executable = motions.ok();
  if (!motions.ok()) {
    outcome.why = motions.describe_failures();
    if (const std::size_t newline = outcome.why.find('\n'); newline != std::string::npos) outcome.why.resize(newline);
    if (outcome.why.size() > 300) outcome.why = outcome.why.substr(0, 297) + "...";
  }
  return outcome;
}

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path root = argc > 1 ? argv[1] : ARTIPLAN_SOURCE_DIR;
  const pddl::Domain domain =
      pddl::load_domain((root / "domains" / articulated::domain_path(articulated::Model::conditional)).string());
  const robot::RobotModel model = robot::RobotModel::from_file((root / "robots/baxter.urdf").string());
  const robot::CollisionGeometry geometry =
      robot::load_collision_geometry((root / "robots/baxter_collision.json").string());

  std::vector<Case> cases;
  {
    // The demo as tools/demo.sh runs it (its workspace), without the disturbance.
    Case demo{"demo (7 x 20 cm)",
              articulated::load_object_description((root / "data/demo/object.json").string()).object,
              robot::load_scene((root / "data/demo/scene.json").string()),
              {1, 1, 1, 1, 1, 1, 0},
              {1, 1, 1, 0, 3, 3, 3},
              -0.35,
              0.15,
              -0.65,
              0.65};
    cases.push_back(demo);
  }
  // Generated: three 20 cm links with j1 0.4 m in front of the robot, centred (the default table frame is 0.65 m
  // ahead), kept on the table 0.2-0.9 m ahead and up to 0.6 m to either side; start and goal drawn at random among
  // the configurations that lie flat there.
  robot::Scene front;
  const articulated::ArticulatedObject three{{0.2, 0.2, 0.2}, {-0.25, -0.05, 0}};
  const double min_x = -0.45, max_x = 0.25, min_y = -0.6, max_y = 0.6;
  std::mt19937_64 random(7);
  const auto lies_flat = [&](const std::vector<int>& steps) {
    std::vector<double> absolute;
    for (int k : steps) absolute.push_back(90.0 * k);
    for (const articulated::Point2& p : articulated::chain_points(three, absolute))
      if (p.x < min_x || p.x > max_x || p.y < min_y || p.y > max_y) return false;
    return !pipeline::self_colliding(three, absolute, 0.02);
  };
  while (cases.size() < 9) {
    Case c{"three links #" + std::to_string(cases.size()), three, front, {}, {}, min_x, max_x, min_y, max_y};
    for (int j = 0; j < 3; ++j) {
      c.initial.push_back(static_cast<int>(random() % 4));
      c.goal.push_back(static_cast<int>(random() % 4));
    }
    if (c.initial != c.goal && lies_flat(c.initial) && lies_flat(c.goal)) cases.push_back(c);
  }

  std::printf(
      "| case | arm pruner | plan length | planning (s) | rotations asked | link poses solved | executable | "
      "motions (s) | why not |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  for (const Case& c : cases) {
    const std::vector<robot::Arm> arms = robot::make_arms(model, c.scene);
    for (const bool ask_arms : {false, true}) {
      const CaseOutcome o = run(c, domain, arms, geometry, ask_arms);
      std::printf("| %s | %s | %s | %.3f | %llu | %llu | %s | %.2f | %s |\n", c.name.c_str(), ask_arms ? "yes" : "no",
                  o.solved ? std::to_string(o.length).c_str() : "-", o.planning_seconds,
                  static_cast<unsigned long long>(o.rotations), static_cast<unsigned long long>(o.link_poses),
                  o.solved ? (o.executable ? "yes" : "no") : "-", o.motion_seconds, o.why.c_str());
      std::fflush(stdout);
    }
  }

  // Motion planning per step on the executable plan of the robot tests (tests/robot/test_motion.cpp).
  {
    const articulated::ArticulatedObject test_object{{0.2, 0.2, 0.2}, {-0.05, -0.35, 90}};
    const std::vector<robot::Arm> arms = robot::make_arms(model, front);
    std::vector<articulated::DecodedStep> steps;
    std::vector<double> absolute{0, 0, 0};
    for (const articulated::Rotation& rotation :
         std::vector<articulated::Rotation>{{3, 1, 90}, {2, -1, 90}, {1, 1, 90}, {3, -1, 90}}) {
      absolute = articulated::apply_rotation(absolute, rotation);
      articulated::DecodedStep step;
      step.rotation = rotation;
      step.absolute_after = absolute;
      steps.push_back(step);
    }
    const auto started = Clock::now();
    const robot::MotionResult result = robot::plan_motions(arms, front, geometry, test_object, {0, 0, 0}, steps);
    const double total = seconds_since(started);
    std::printf(
        "\nthree-link test plan: %s, %zu steps, targets %.3f s, motions %.3f s (total %.3f s), %zu transits "
        "(%zu planned by RRT-Connect), %llu collision checks (%.0f checks/s in the motion phase), trajectory "
        "%.1f s, %zu knots\n",
        result.ok() ? "executable" : "NOT executable", result.targets.steps.size(), result.statistics.targets_seconds,
        result.statistics.collision_seconds, total, result.statistics.transits, result.statistics.planned_transits,
        static_cast<unsigned long long>(result.statistics.collision_checks),
        static_cast<double>(result.statistics.motion_checks) / result.statistics.collision_seconds,
        result.trajectory.duration(), result.trajectory.points.size());
    for (std::size_t k = 0; k < result.statistics.step_seconds.size(); ++k)
      std::printf("  step %zu: motions planned and checked in %.3f s\n", k + 1, result.statistics.step_seconds[k]);
  }

  // The checker's rate on random configurations of both arms over the demo scene.
  const Case& demo = cases.front();
  const std::vector<robot::Arm> arms = robot::make_arms(model, demo.scene);
  const robot::CollisionChecker checker(geometry, arms, demo.scene, demo.object);
  std::vector<robot::WorldState> states;
  for (const Eigen::VectorXd& q : robot::spread_configurations(arms[0].chain, 2000, 11)) {
    robot::WorldState state;
    state.arms = {{q, false, 0}, {arms[1].start, false, 0}};
    state.absolute_deg = {90, 90, 90, 90, 90, 90, 0};
    states.push_back(state);
  }
  std::size_t colliding = 0;
  const auto started = Clock::now();
  for (int repeat = 0; repeat < 5; ++repeat)
    for (const robot::WorldState& state : states) colliding += checker.check(state) ? 1 : 0;
  const double elapsed = seconds_since(started);
  std::printf("\ncollision checks: %zu states in %.3f s = %.0f checks/s (%.0f %% of random left-arm states collide)\n",
              states.size() * 5, elapsed, static_cast<double>(states.size() * 5) / elapsed,
              100.0 * static_cast<double>(colliding) / static_cast<double>(states.size() * 5));
  return 0;
}
