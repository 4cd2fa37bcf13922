#pragma once
// Inverse kinematics for a serial chain: full pose targets (position and orientation), solved by
// Levenberg–Marquardt (damped least squares with adaptive damping) inside the joint limits, seeded first from
// the caller's configuration (continuity along a path) and then from deterministic pseudo-random restarts.

#include <Eigen/Geometry>
#include <cstdint>
#include <numbers>
#include <vector>

#include "artiplan/robot/chain.hpp"

namespace artiplan::robot {

enum class IkStatus {
  solved,        ///< within the tolerances and the joint limits
  out_of_reach,  ///< no configuration reaches the pose, even ignoring joint limits (too far, or wrong orientation)
  joint_limits,  ///< the geometry reaches the pose, but only outside the joint limits
};
const char* to_string(IkStatus status);

struct IkOptions {
  double position_tolerance = 1e-3;                       ///< metres
  double orientation_tolerance = std::numbers::pi / 360;  ///< radians (0.5°)
  int max_iterations = 120;                               ///< per attempt
  int restarts = 40;                                      ///< random restarts after the seeded attempt
  /// Metres per radian: how much an orientation error weighs against a position error.
  double orientation_weight = 0.2;
  std::uint64_t random_seed = 0x5eed;  ///< restarts are a pure function of this and the inputs
  /// When the limited solve fails, try again ignoring the limits to tell joint_limits from out_of_reach.
  bool classify_failure = true;
};

struct IkResult {
  IkStatus status = IkStatus::out_of_reach;
  Eigen::VectorXd q;             ///< the solution, or the best configuration found (within limits)
  double position_error = 0;     ///< metres, of q
  double orientation_error = 0;  ///< radians, of q
  int attempts = 0;              ///< seeded attempt plus restarts used
  [[nodiscard]] bool ok() const { return status == IkStatus::solved; }
};

/// Solves for `target` (the tip pose in the chain's base frame), starting from `seed` (dof() values; clamped
/// into the limits). Deterministic: the same inputs give the same result.
IkResult solve_ik(const KinematicChain& chain, const Eigen::Isometry3d& target, const Eigen::VectorXd& seed,
                  const IkOptions& options = {});

/// `count` configurations drawn uniformly within the joint limits (±π for continuous joints): seeds that reach
/// the different solution branches of a pose. A pure function of the seed, the same on every platform.
std::vector<Eigen::VectorXd> spread_configurations(const KinematicChain& chain, std::size_t count, std::uint64_t seed);

/// Position error (m) and orientation error (rad, the angle of R_target·R_actualᵀ) between two poses.
double position_distance(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b);
double orientation_distance(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b);

}  // namespace artiplan::robot
