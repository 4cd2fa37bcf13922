#pragma once
// From plan steps to motions a real robot can execute: joint targets (plan_targets) whose every waypoint is free
// of collisions, the motions between them checked segment by segment (transits replanned with OMPL when the
// straight line collides), and one time-parameterised trajectory for both arms. For every step:
//   1. the holding arm: transit to above its link, down, close;      (the other arm still)
//   2. the rotating arm: transit to its pre-grasp, down, close;       (the holder still, closed on its link)
//   3. the rotating arm turns the link along the arc;                 (the holder still; the object moves)
//   4. both open; the rotating arm and then the holding arm go up.
// See docs/robot.md.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "artiplan/articulated/decoding.hpp"
#include "artiplan/robot/collision.hpp"
#include "artiplan/robot/targets.hpp"
#include "artiplan/robot/trajectory.hpp"
#include "artiplan/robot/transit.hpp"

namespace artiplan::robot {

struct MotionOptions {
  TargetOptions targets;  ///< its `accept` is set by plan_motions (collision-free waypoints)
  CollisionOptions collision;
  TransitOptions transit;
  TrajectoryLimits limits;
};

/// A motion that cannot be made: which step, which arm, which phase, and why (the colliding pair, the planner).
struct MotionFailure {
  std::size_t step = 0;
  std::string arm;
  std::string phase;  ///< transit, approach, arc, retreat, hold-approach, hold-retreat
  std::string reason;
  [[nodiscard]] std::string describe() const;
};

struct MotionStatistics {
  std::size_t transits = 0;            ///< free transits made
  std::size_t planned_transits = 0;    ///< of which the straight line collided and RRT-Connect planned one
  std::uint64_t collision_checks = 0;  ///< states checked, waypoint checks of plan_targets included
  std::uint64_t motion_checks = 0;     ///< of which in the motion phase (segments, transits)
  double collision_seconds = 0;        ///< time spent in motion checks and transit planning
  std::vector<double> step_seconds;    ///< per step: targets excluded, motions and their checks
  double targets_seconds = 0;          ///< plan_targets with its waypoint collision checks
};

struct MotionResult {
  TargetsResult targets;
  Trajectory trajectory;                ///< up to the first failure
  std::vector<MotionFailure> failures;  ///< empty when the whole plan can be executed
  MotionStatistics statistics;
  [[nodiscard]] bool ok() const { return targets.feasible() && failures.empty(); }
  /// Every reason the plan cannot be executed, one per line (infeasible targets, then motion failures).
  [[nodiscard]] std::string describe_failures() const;
};

/// The collision check plan_motions makes of every candidate assignment of a step (its TargetOptions::accept), with
/// the object's orientations `before` the step: every waypoint of the rotating arm with the other arm at its hold
/// (for j1: at its park pose), every segment between them with the object turning along the arc (the sweep), and
/// the hold with the way down to it and back up (the approach height of `scene`, solved with `ik`) with the rotating
/// arm at its park pose (where it waits when it is in the holder's way). The failure (the waypoint and the colliding
/// pair), or nothing when the candidate is free.
std::optional<ArmFailure> check_candidate(const CollisionChecker& checker, const std::vector<Arm>& arms,
                                          const Scene& scene, const IkOptions& ik, const StepTargets& candidate,
                                          const std::vector<double>& before);

/// Plans the targets and the motions of every step; stops at the first step that cannot be done.
MotionResult plan_motions(const std::vector<Arm>& arms, const Scene& scene, const CollisionGeometry& geometry,
                          const articulated::ArticulatedObject& object, const std::vector<double>& initial_absolute,
                          const std::vector<articulated::DecodedStep>& steps, const MotionOptions& options = {});

}  // namespace artiplan::robot
