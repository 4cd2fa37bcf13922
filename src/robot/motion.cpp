// Plan steps to collision-checked motions and one trajectory for both arms.
#include "artiplan/robot/motion.hpp"

#include <chrono>
#include <cmath>

#include "robot/clock.hpp"

namespace artiplan::robot {

namespace {

using detail::Clock;
using detail::seconds_since;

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

/// The hold pose lifted by the approach height, solved by continuation from the hold (small lifts, each seeded from
/// the last) so that going straight down onto the link and back up keeps the arm on its branch; or why not.
std::optional<Eigen::VectorXd> lift_hold(const Arm& arm, const Scene& scene, IkOptions ik,
                                         const Eigen::VectorXd& hold_q, std::string& why) {
  const Eigen::Isometry3d hold_pose = forward_kinematics(arm.chain, hold_q);
  ik.restarts = 0;
  ik.classify_failure = false;
  Eigen::VectorXd q = hold_q;
  constexpr int lifts = 5;
  for (int k = 1; k <= lifts; ++k) {
    Eigen::Isometry3d lifted = hold_pose;
    lifted.translation().z() += scene.grasp.approach_height * k / lifts;
    const IkResult solved = solve_ik(arm.chain, lifted, q, ik);
    if (!solved.ok() || (solved.q - q).cwiseAbs().maxCoeff() > scene.grasp.max_joint_step) {
      why = "no configuration near the hold reaches the pose " +
            std::to_string(static_cast<int>(std::lround(scene.grasp.approach_height * k / lifts * 1000))) +
            " mm above it";
      return std::nullopt;
    }
    q = solved.q;
  }
  return q;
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
      if (!lift(s, holder, targets.holding.q, above_hold)) return false;
      // The holder goes first. When the other arm's pose is in its way, the other arm parks first, and then the
      // holder goes (the candidate check of the targets made sure that the hold is free of the parked arm).
      const Snapshot before_hold = snapshot();
      if (!hold(s, holder, above_hold, targets.holding)) {
        if (world_.arms[rotator].q.isApprox(arms_[rotator].park)) return false;
        restore(before_hold);
        if (!transit(s, rotator, arms_[rotator].park, "park")) return false;
        if (!hold(s, holder, above_hold, targets.holding)) return false;
      }
    } else if (!world_.arms[holder].q.isApprox(arms_[holder].park)) {
      if (!transit(s, holder, arms_[holder].park, "park")) return false;  // j1: nothing to hold, out of the way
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
    if (targets.holding.holds) {
      // Up from the link; when the other arm, retreated above its own link, is in the way, it parks first.
      const Snapshot before_retreat = snapshot();
      if (!straight(s, holder, above_hold, "hold-retreat")) {
        restore(before_retreat);
        if (!transit(s, rotator, arms_[rotator].park, "park") || !straight(s, holder, above_hold, "hold-retreat"))
          return false;
      }
    }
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

  /// Everything a failed attempt changes, to go back and try otherwise.
  struct Snapshot {
    WorldState world;
    TrajectoryBuilder builder;
    std::size_t failures, transits, planned_transits;
  };
  Snapshot snapshot() const {
    return {world_, builder_, result_.failures.size(), result_.statistics.transits,
            result_.statistics.planned_transits};
  }
  void restore(const Snapshot& saved) {
    world_ = saved.world;
    builder_ = saved.builder;
    result_.failures.resize(saved.failures);
    result_.statistics.transits = saved.transits;
    result_.statistics.planned_transits = saved.planned_transits;
  }

  bool lift(std::size_t step, std::size_t holder, const Eigen::VectorXd& hold_q, Eigen::VectorXd& above) {
    std::string why;
    const std::optional<Eigen::VectorXd> lifted = lift_hold(arms_[holder], scene_, options_.targets.ik, hold_q, why);
    if (!lifted) {
      fail(step, arms_[holder].name, "hold-approach", why);
      return false;
    }
    above = *lifted;
    return true;
  }

  /// The holder: transit to above its link, straight down, close.
  bool hold(std::size_t step, std::size_t holder, const Eigen::VectorXd& above, const HoldTarget& target) {
    return transit(step, holder, above, "hold-transit") && straight(step, holder, target.q, "hold-approach") &&
           grip(step, holder, true, target.link);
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
      builder_.move(positions(), {step, phase, arms_[arm].name, transit.straight ? "straight" : "rrt-connect"});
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

std::optional<ArmFailure> check_candidate(const CollisionChecker& checker, const std::vector<Arm>& arms,
                                          const Scene& scene, const IkOptions& ik, const StepTargets& candidate,
                                          const std::vector<double>& before) {
  const std::size_t holder = index_of(arms, candidate.holding.arm);
  const std::size_t rotator = 1 - holder;
  const std::vector<Waypoint>& waypoints = candidate.rotating.waypoints;
  const auto failure = [&](const Waypoint& waypoint, std::size_t index, const Contact& contact) {
    return ArmFailure{candidate.rotating.arm,
                      "rotating",
                      candidate.rotating.link,
                      waypoint.kind,
                      index,
                      waypoint.pose.position,
                      waypoint.pose.yaw_deg,
                      FailureReason::collision,
                      contact.describe()};
  };
  WorldState world;
  world.arms.resize(2);
  world.arms[holder] = {candidate.holding.q, candidate.holding.holds,
                        candidate.holding.holds ? candidate.holding.link : 0};
  world.absolute_deg = before;
  if (candidate.holding.holds) {
    // The rotating arm parks when it is in the holder's way: the hold, and the way down to it and back up, must
    // leave room for that.
    world.arms[rotator] = {arms[rotator].park, false, 0};
    std::optional<Contact> contact = checker.check(world);
    std::string why;
    if (!contact) {
      if (const std::optional<Eigen::VectorXd> above = lift_hold(arms[holder], scene, ik, candidate.holding.q, why)) {
        WorldState lifted = world;
        lifted.arms[holder] = {*above, false, 0};
        contact = checker.check_motion(lifted, world);
      }
    }
    if (contact || !why.empty()) {
      ArmFailure parked = failure(waypoints.front(), 0, contact.value_or(Contact{}));
      if (!contact) {
        parked.reason = FailureReason::out_of_reach;
        parked.detail = why;
      }
      parked.arm = candidate.holding.arm;
      parked.role = "holding";
      parked.link = candidate.holding.link;
      parked.waypoint = WaypointKind::grasp;
      parked.position = candidate.holding.pose.position;
      parked.yaw_deg = candidate.holding.pose.yaw_deg;
      parked.detail += " (the other arm parked)";
      return parked;
    }
  }
  const std::vector<std::vector<double>> objects = waypoint_objects(waypoints, before, candidate.rotation);
  // Every waypoint, and every segment after the first (the grasped motions: approach, arc, release, retreat).
  WorldState previous;
  for (std::size_t w = 0; w < waypoints.size(); ++w) {
    const Waypoint& waypoint = waypoints[w];
    world.arms[rotator] = {waypoint.q, waypoint.gripper_closed, waypoint.gripper_closed ? candidate.rotating.link : 0};
    world.absolute_deg = objects[w];
    std::optional<Contact> contact = checker.check(world);
    if (!contact && w > 0) {
      // The segment is made in the gripper state of its start (the gripper changes at the waypoints).
      WorldState to = world;
      to.arms[rotator].closed = previous.arms[rotator].closed;
      to.arms[rotator].grasped_link = previous.arms[rotator].grasped_link;
      contact = checker.check_motion(previous, to);
    }
    if (contact) return failure(waypoint, w, *contact);
    previous = world;
  }
  return std::nullopt;
}

MotionResult plan_motions(const std::vector<Arm>& arms, const Scene& scene, const CollisionGeometry& geometry,
                          const articulated::ArticulatedObject& object, const std::vector<double>& initial_absolute,
                          const std::vector<articulated::DecodedStep>& steps, const MotionOptions& options) {
  const CollisionChecker checker(geometry, arms, scene, object, options.collision);
  MotionResult result;

  // Targets whose every waypoint and grasped segment is free of collisions (else the next candidate is tried).
  TargetOptions target_options = options.targets;
  target_options.accept = [&](const StepTargets& candidate, const std::vector<double>& before) {
    return check_candidate(checker, arms, scene, options.targets.ik, candidate, before);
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
