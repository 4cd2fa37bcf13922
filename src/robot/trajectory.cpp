// Rest-to-rest straight joint-space motions with synchronised trapezoidal profiles.
#include "artiplan/robot/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace artiplan::robot {

TrajectoryBuilder::TrajectoryBuilder(const std::vector<Arm>& arms, const std::vector<Eigen::VectorXd>& start,
                                     TrajectoryLimits limits)
    : limits_(limits), current_(start) {
  if (arms.size() != start.size()) throw std::invalid_argument("trajectory: one start configuration per arm");
  if (!(limits.acceleration > 0) || !(limits.velocity_scale > 0) || !(limits.default_velocity > 0))
    throw std::invalid_argument("trajectory: the limits must be positive");
  trajectory_.max_acceleration = limits.acceleration;
  for (const Arm& arm : arms) {
    const auto n = static_cast<Eigen::Index>(arm.chain.dof());
    trajectory_.arm_names.push_back(arm.name);
    trajectory_.joint_names.push_back(arm.chain.joint_names());
    Eigen::VectorXd lower(n), upper(n), velocity(n);
    for (Eigen::Index j = 0; j < n; ++j) {
      const ChainJoint& joint = arm.chain.joints[static_cast<std::size_t>(j)];
      lower[j] = joint.lower;
      upper[j] = joint.upper;
      velocity[j] = (joint.max_velocity > 0 ? joint.max_velocity : limits.default_velocity) * limits.velocity_scale;
    }
    trajectory_.lower.push_back(lower);
    trajectory_.upper.push_back(upper);
    trajectory_.max_velocity.push_back(velocity);
  }
  std::vector<Eigen::VectorXd> zero;
  for (const Eigen::VectorXd& q : start) zero.push_back(Eigen::VectorXd::Zero(q.size()));
  push(0, current_, zero);
}

void TrajectoryBuilder::push(double time, const std::vector<Eigen::VectorXd>& positions,
                             const std::vector<Eigen::VectorXd>& velocities) {
  trajectory_.points.push_back({time, positions, velocities});
}

void TrajectoryBuilder::move(const std::vector<Eigen::VectorXd>& to, const TrajectorySegment& label) {
  if (to.size() != current_.size()) throw std::invalid_argument("trajectory: one target per arm");
  // The path is q(s) = from + s·Δ, s in [0, 1]. The slowest joint sets the largest speed and acceleration of s.
  double s_velocity = std::numeric_limits<double>::infinity();
  double s_acceleration = std::numeric_limits<double>::infinity();
  for (std::size_t a = 0; a < to.size(); ++a) {
    const Eigen::VectorXd delta = to[a] - current_[a];
    for (Eigen::Index j = 0; j < delta.size(); ++j) {
      const double d = std::abs(delta[j]);
      if (d < 1e-12) continue;
      s_velocity = std::min(s_velocity, trajectory_.max_velocity[a][j] / d);
      s_acceleration = std::min(s_acceleration, limits_.acceleration / d);
    }
  }
  const double start = trajectory_.duration();
  TrajectorySegment segment = label;
  segment.start = start;
  if (!std::isfinite(s_velocity)) {  // nothing moves
    segment.end = start;
    trajectory_.segments.push_back(segment);
    return;
  }
  const std::vector<Eigen::VectorXd> from = current_;
  auto at = [&](double s, double s_dot, double time) {
    std::vector<Eigen::VectorXd> positions, velocities;
    for (std::size_t a = 0; a < to.size(); ++a) {
      positions.push_back(from[a] + s * (to[a] - from[a]));
      velocities.push_back(s_dot * (to[a] - from[a]));
    }
    push(time, positions, velocities);
  };
  // Triangle when the peak speed is not reached within half the path, trapezoid otherwise.
  if (s_velocity * s_velocity / s_acceleration >= 1.0) {
    const double ramp = std::sqrt(1.0 / s_acceleration);
    at(0.5, s_acceleration * ramp, start + ramp);
    at(1.0, 0.0, start + 2 * ramp);
  } else {
    const double ramp = s_velocity / s_acceleration;
    const double ramp_s = 0.5 * s_velocity * ramp;
    const double cruise = (1.0 - 2 * ramp_s) / s_velocity;
    at(ramp_s, s_velocity, start + ramp);
    at(1.0 - ramp_s, s_velocity, start + ramp + cruise);
    at(1.0, 0.0, start + 2 * ramp + cruise);
  }
  current_ = to;
  trajectory_.points.back().positions = to;  // exact end values, free of rounding
  segment.end = trajectory_.duration();
  trajectory_.segments.push_back(segment);
}

void TrajectoryBuilder::grip(std::size_t arm, bool closed, const TrajectorySegment& label) {
  const double start = trajectory_.duration();
  trajectory_.grippers.push_back({start, arm, closed});
  std::vector<Eigen::VectorXd> zero;
  for (const Eigen::VectorXd& q : current_) zero.push_back(Eigen::VectorXd::Zero(q.size()));
  push(start + limits_.gripper_seconds, current_, zero);
  TrajectorySegment segment = label;
  segment.start = start;
  segment.end = trajectory_.duration();
  trajectory_.segments.push_back(segment);
}

}  // namespace artiplan::robot
