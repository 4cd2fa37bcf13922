#pragma once
// Time-parameterised trajectories for two arms moving together. Every motion is a straight line in joint space
// from rest to rest with a trapezoidal (or triangular) speed profile, as fast as the slowest joint allows within
// its velocity limit (the URDF's) and the acceleration bound; both arms share the same clock, so an arm that does
// not take part in a motion stands still for its whole duration (the holding arm while the other turns a link).
// Knots are written at every change of acceleration, with positions and velocities: cubic Hermite interpolation
// between consecutive knots reproduces the motion exactly (each piece is a polynomial of degree ≤ 2).

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "artiplan/robot/targets.hpp"

namespace artiplan::robot {

struct TrajectoryLimits {
  double acceleration = 2.0;      ///< rad/s² for every joint (MoveIt's Baxter configuration uses 2.0)
  double velocity_scale = 1.0;    ///< fraction of the URDF velocity limits used
  double gripper_seconds = 1.0;   ///< both arms still while a gripper opens or closes
  double default_velocity = 1.0;  ///< rad/s for a joint whose URDF gives no velocity limit
};

struct TrajectoryPoint {
  double time = 0;                          ///< s from the start
  std::vector<Eigen::VectorXd> positions;   ///< per arm
  std::vector<Eigen::VectorXd> velocities;  ///< per arm
};

struct GripperEvent {
  double time = 0;  ///< when the gripper starts to move; it has finished gripper_seconds later
  std::size_t arm = 0;
  bool closed = false;
};

/// One motion of the trajectory, for the record: which step, what for, which arm moved, how it was planned.
struct TrajectorySegment {
  std::size_t step = 0;  ///< 1-based plan step
  std::string kind;      ///< transit, approach, arc, retreat, grip, release
  std::string arm;       ///< the arm that moves ("both" or "" when none does)
  std::string planner;   ///< "straight" or "rrt-connect"
  double start = 0, end = 0;
};

struct Trajectory {
  std::vector<std::string> arm_names;
  std::vector<std::vector<std::string>> joint_names;
  std::vector<Eigen::VectorXd> lower, upper, max_velocity;  ///< per arm, per joint
  double max_acceleration = 0;
  std::vector<TrajectoryPoint> points;  ///< knots, times non-decreasing, first at 0
  std::vector<GripperEvent> grippers;
  std::vector<TrajectorySegment> segments;
  [[nodiscard]] double duration() const { return points.empty() ? 0 : points.back().time; }
};

/// Builds a trajectory motion by motion.
class TrajectoryBuilder {
 public:
  /// Starts with the arms at rest at `start` (per arm).
  TrajectoryBuilder(const std::vector<Arm>& arms, const std::vector<Eigen::VectorXd>& start,
                    TrajectoryLimits limits = {});
  /// Moves every arm in a straight line to `to` (per arm), from rest to rest, all joints arriving together.
  void move(const std::vector<Eigen::VectorXd>& to, const TrajectorySegment& label);
  /// Opens or closes one arm's gripper; both arms wait gripper_seconds.
  void grip(std::size_t arm, bool closed, const TrajectorySegment& label);
  [[nodiscard]] const std::vector<Eigen::VectorXd>& current() const { return current_; }
  [[nodiscard]] const Trajectory& trajectory() const { return trajectory_; }

 private:
  void push(double time, const std::vector<Eigen::VectorXd>& positions, const std::vector<Eigen::VectorXd>& velocities);
  TrajectoryLimits limits_;
  std::vector<Eigen::VectorXd> current_;
  Trajectory trajectory_;
};

/// trajectory.json (format artiplan-trajectory, version 1; schema in docs/robot.md).
std::string write_trajectory_json(const Trajectory& trajectory, const std::string& robot_name);
/// One row per knot: time, then every arm's positions, then every arm's velocities.
std::string write_trajectory_csv(const Trajectory& trajectory);
/// Joint positions over time, one panel per arm, each joint's limits drawn as dashed lines in its colour, the
/// segments shaded by kind.
std::string write_trajectory_svg(const Trajectory& trajectory, const std::string& caption);

}  // namespace artiplan::robot
