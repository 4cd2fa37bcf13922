// Plan steps to collision-checked motions and one trajectory for both arms.
#include "artiplan/robot/motion.hpp"

#include <chrono>
#include <cmath>

namespace artiplan::robot {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// The object's orientations `fraction` of the way through `rotation` from `before`, without wrapping.
std::vector<double> turned(const std::vector<double>& before, const articulated::Rotation& rotation, double fraction) {
  std::vector<double> absolute = before;
  for (std::size_t k = rotation.joint - 1; k < absolute.size(); ++k)
    absolute[k] += rotation.direction * rotation.angle_deg * fraction;
  return absolute;
}

std::size_t count_arcs(const std::vector<Waypoint>& waypoints) {
  std::size_t arcs = 0;
  for (const Waypoint& waypoint : waypoints) arcs += waypoint.kind == WaypointKind::arc ? 1 : 0;
  return arcs;
}

/// The object's orientations at each of the rotating arm's waypoints.
std::vector<std::vector<double>> waypoint_objects(const std::vector<Waypoint>& waypoints,
                                                  const std::vector<double>& before,
                                                  const articulated::Rotation& rotation) {
  const std::size_t arcs = count_arcs(waypoints);
  std::vector<std::vector<double>> objects;
  std::size_t arc = 0;
  bool turned_already = false;
  for (const Waypoint& waypoint : waypoints) {
    if (waypoint.kind == WaypointKind::arc) {
      ++arc;
      turned_already = arc == arcs;
      objects.push_back(turned(before, rotation, static_cast<double>(arc) / static_cast<double>(arcs)));
    } else {
      objects.push_back(turned_already ? turned(before, rotation, 1.0) : before);
    }
  }
  return objects;
}

std::size_t index_of(const std::vector<Arm>& arms, const std::string& name) {
  return name == arms[0].name ? 0 : 1;
}

class StepPlanner {
 public:
  StepPlanner(const std::vector<Arm>& arms, const Scene& scene, const CollisionChecker& checker,
              const MotionOptions& options, MotionResult& result, const std::vector<double>& initial)
      : arms_(arms),
        scene_(scene),
        checker_(checker),
        options_(options),
        result_(result),
        builder_(arms, starts(arms), options.limits) {
    for (const Arm& arm : arms) world_.arms.push_back({arm.start, false, 0});
    world_.absolute_deg = initial;
  }

  bool start() {
    if (const auto contact = checker_.check(world_)) {
      fail(0, "both", "start", "the arms' start configuration collides: " + contact->describe());
      return false;
    }
    return true;
  }

  bool step(const StepTargets& targets) {
    const std::size_t s = targets.index;
    const std::size_t holder = index_of(arms_, targets.holding.arm);
    const std::size_t rotator = 1 - holder;
    const std::vector<double> before = world_.absolute_deg;
    Eigen::VectorXd above_hold;
    if (targets.holding.holds) {
      // Straight down onto the link and back up: the hold pose lifted by the approach height, solved by
      // continuation from the hold (small lifts, each seeded from the last) so the arm stays on its branch.
      const Eigen::Isometry3d hold_pose = forward_kinematics(arms_[holder].chain, targets.holding.q);
      IkOptions ik = options_.targets.ik;
      ik.restarts = 0;
      ik.classify_failure = false;
      Eigen::VectorXd q = targets.holding.q;
      constexpr int lifts = 5;
      for (int k = 1; k <= lifts; ++k) {
        Eigen::Isometry3d lifted = hold_pose;
        lifted.translation().z() += scene_.grasp.approach_height * k / lifts;
        const IkResult solved = solve_ik(arms_[holder].chain, lifted, q, ik);
        if (!solved.ok() || (solved.q - q).cwiseAbs().maxCoeff() > scene_.grasp.max_joint_step) {
          fail(s, arms_[holder].name, "hold-approach",
               "no configuration near the hold reaches the pose " +
                   std::to_string(static_cast<int>(std::lround(scene_.grasp.approach_height * k / lifts * 1000))) +
                   " mm above it");
          return false;
        }
        q = solved.q;
      }
      above_hold = q;
      if (!transit(s, holder, above_hold, "hold-transit")) return false;
      if (!straight(s, holder, targets.holding.q, "hold-approach")) return false;
      if (!grip(s, holder, true, targets.holding.link)) return false;
    }
    const std::vector<Waypoint>& waypoints = targets.rotating.waypoints;
    const std::vector<std::vector<double>> objects = waypoint_objects(waypoints, before, targets.rotation);
    for (std::size_t w = 0; w < waypoints.size(); ++w) {
      const Waypoint& waypoint = waypoints[w];
      bool ok = true;
      switch (waypoint.kind) {
        case WaypointKind::pre_grasp:
          ok = transit(s, rotator, waypoint.q, "transit");
          break;
        case WaypointKind::grasp:
          ok = straight(s, rotator, waypoint.q, "approach") && grip(s, rotator, true, targets.rotating.link);
          break;
        case WaypointKind::arc:
          ok = straight(s, rotator, waypoint.q, "arc", &objects[w]);
          break;
        case WaypointKind::release:
          ok = straight(s, rotator, waypoint.q, "arc", &objects[w]) && grip(s, rotator, false, 0) &&
               (!targets.holding.holds || grip(s, holder, false, 0));
          break;
        case WaypointKind::retreat:
          ok = straight(s, rotator, waypoint.q, "retreat");
          break;
      }
      if (!ok) return false;
    }
    if (targets.holding.holds && !straight(s, holder, above_hold, "hold-retreat")) return false;
    return true;
  }

  [[nodiscard]] const Trajectory& trajectory() const { return builder_.trajectory(); }
  [[nodiscard]] const std::vector<double>& object() const { return world_.absolute_deg; }

 private:
  static std::vector<Eigen::VectorXd> starts(const std::vector<Arm>& arms) {
    std::vector<Eigen::VectorXd> q;
    for (const Arm& arm : arms) q.push_back(arm.start);
    return q;
  }

  void fail(std::size_t step, const std::string& arm, const std::string& phase, const std::string& reason) {
    result_.failures.push_back({step, arm, phase, reason});
  }

  std::vector<Eigen::VectorXd> positions() const {
    std::vector<Eigen::VectorXd> q;
    for (const ArmState& arm : world_.arms) q.push_back(arm.q);
    return q;
  }

  /// A free transit of one arm: straight when that is free, else planned.
  bool transit(std::size_t step, std::size_t arm, const Eigen::VectorXd& goal, const std::string& phase) {
    TransitOptions transit_options = options_.transit;
    transit_options.seed = options_.transit.seed + 1000003ULL * step + 7919ULL * arm;
    const TransitResult transit = plan_transit(checker_, world_, arm, goal, transit_options);
    ++result_.statistics.transits;
    if (!transit.ok) {
      fail(step, arms_[arm].name, phase, transit.reason);
      return false;
    }
    if (!transit.straight) ++result_.statistics.planned_transits;
    for (std::size_t k = 1; k < transit.path.size(); ++k) {
      world_.arms[arm].q = transit.path[k];
      builder_.move(positions(), {step, "transit", arms_[arm].name, transit.straight ? "straight" : "rrt-connect"});
    }
    return true;
  }

  /// A grasped or approach motion: it must be free as a straight segment (the object moving along, when given).
  bool straight(std::size_t step, std::size_t arm, const Eigen::VectorXd& goal, const std::string& phase,
                const std::vector<double>* object = nullptr) {
    WorldState target = world_;
    target.arms[arm].q = goal;
    if (object != nullptr) target.absolute_deg = *object;
    double fraction = 0;
    if (const auto contact = checker_.check_motion(world_, target, &fraction)) {
      fail(step, arms_[arm].name, phase,
           contact->describe() + " at " + std::to_string(static_cast<int>(std::lround(fraction * 100))) +
               "% of the straight segment");
      return false;
    }
    world_ = target;
    builder_.move(positions(), {step, phase, arms_[arm].name, "straight"});
    return true;
  }

  bool grip(std::size_t step, std::size_t arm, bool closed, std::size_t link) {
    world_.arms[arm].closed = closed;
    world_.arms[arm].grasped_link = link;
    if (const auto contact = checker_.check(world_)) {
      fail(step, arms_[arm].name, closed ? "grip" : "release", contact->describe());
      return false;
    }
    builder_.grip(arm, closed, {step, closed ? "grip" : "release", arms_[arm].name, ""});
    return true;
  }

  const std::vector<Arm>& arms_;
  const Scene& scene_;
  const CollisionChecker& checker_;
  const MotionOptions& options_;
  MotionResult& result_;
  TrajectoryBuilder builder_;
  WorldState world_;
};

}  // namespace

std::string MotionFailure::describe() const {
  return "step " + std::to_string(step) + ": " + arm + " arm, " + phase + ": " + reason;
}

std::string MotionResult::describe_failures() const {
  std::string text;
  for (const InfeasibleStep& step : targets.infeasible) text += step.describe() + "\n";
  for (const MotionFailure& failure : failures) text += failure.describe() + "\n";
  return text;
}

MotionResult plan_motions(const std::vector<Arm>& arms, const Scene& scene, const CollisionGeometry& geometry,
                          const articulated::ArticulatedObject& object, const std::vector<double>& initial_absolute,
                          const std::vector<articulated::DecodedStep>& steps, const MotionOptions& options) {
  const CollisionChecker checker(geometry, arms, scene, object, options.collision);
  MotionResult result;

  // Targets whose every waypoint is free of collisions (the other assignment is tried when one is not).
  TargetOptions target_options = options.targets;
  target_options.accept = [&](const StepTargets& candidate,
                              const std::vector<double>& before) -> std::optional<ArmFailure> {
    const std::size_t holder = index_of(arms, candidate.holding.arm);
    WorldState world;
    world.arms.resize(2);
    world.arms[holder] = {candidate.holding.q, candidate.holding.holds,
                          candidate.holding.holds ? candidate.holding.link : 0};
    const std::vector<Waypoint>& waypoints = candidate.rotating.waypoints;
    const std::vector<std::vector<double>> objects = waypoint_objects(waypoints, before, candidate.rotation);
    // Every waypoint, and every segment after the first (the grasped motions: approach, arc, release, retreat).
    WorldState previous;
    for (std::size_t w = 0; w < waypoints.size(); ++w) {
      const Waypoint& waypoint = waypoints[w];
      world.arms[1 - holder] = {waypoint.q, waypoint.gripper_closed,
                                waypoint.gripper_closed ? candidate.rotating.link : 0};
      world.absolute_deg = objects[w];
      std::optional<Contact> contact = checker.check(world);
      if (!contact && w > 0) {
        // The segment is made in the gripper state of its start (the gripper changes at the waypoints).
        WorldState to = world;
        to.arms[1 - holder].closed = previous.arms[1 - holder].closed;
        to.arms[1 - holder].grasped_link = previous.arms[1 - holder].grasped_link;
        contact = checker.check_motion(previous, to);
      }
      if (contact)
        return ArmFailure{candidate.rotating.arm,
                          "rotating",
                          candidate.rotating.link,
                          waypoint.kind,
                          w,
                          waypoint.pose.position,
                          waypoint.pose.yaw_deg,
                          FailureReason::collision,
                          contact->describe()};
      previous = world;
    }
    return std::nullopt;
  };
  const auto targets_started = Clock::now();
  result.targets = plan_targets(arms, scene, object, initial_absolute, steps, target_options);
  result.statistics.targets_seconds = seconds_since(targets_started);

  StepPlanner planner(arms, scene, checker, options, result, initial_absolute);
  const std::uint64_t checks_before_motions = checker.checks();
  const auto motions_started = Clock::now();
  if (planner.start()) {
    for (const StepTargets& step : result.targets.steps) {
      const auto step_started = Clock::now();
      const bool ok = planner.step(step);
      result.statistics.step_seconds.push_back(seconds_since(step_started));
      if (!ok) break;
    }
  }
  result.statistics.collision_seconds = seconds_since(motions_started);
  result.statistics.collision_checks = checker.checks();
  result.statistics.motion_checks = checker.checks() - checks_before_motions;
  result.trajectory = planner.trajectory();
  return result;
}

}  // namespace artiplan::robot
