#pragma once
// Free transits of one arm while everything else stands still: the straight joint-space segment when it is free
// of collisions, else a path planned by OMPL's RRT-Connect in the arm's joint space (every state and every edge
// checked by the CollisionChecker), then shortened by shortcutting. Deterministic for a fixed seed: OMPL's own
// random sources are replaced by a seeded sampler, the search stops after a number of iterations (a wall-clock
// budget is only a safety net), and the shortcuts are drawn from the same seed.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "artiplan/robot/collision.hpp"

namespace artiplan::robot {

struct TransitOptions {
  std::uint64_t seed = 1;
  std::size_t max_iterations = 4000;  ///< RRT-Connect iterations (deterministic budget)
  /// Optional wall-clock cap for real-time use. Off by default: reaching it makes the result depend on the
  /// machine and its load, while the iteration budget alone gives the same path everywhere.
  double max_seconds = std::numeric_limits<double>::infinity();
  double range = 0.6;  ///< rad: longest edge RRT-Connect adds (joint-space L2)
  std::size_t shortcut_attempts = 60;
};

struct TransitResult {
  bool ok = false;
  bool straight = false;              ///< the straight segment was free; no planning needed
  std::vector<Eigen::VectorXd> path;  ///< from start to goal inclusive (two entries when straight)
  std::string reason;                 ///< why not, when not ok
  std::size_t iterations = 0;
  double seconds = 0;
};

/// A path for arm `arm` from its configuration in `world` to `goal`, with the other arm and the object as in
/// `world`. Fails (with the reason) when an end collides or no path is found within the budget.
TransitResult plan_transit(const CollisionChecker& checker, const WorldState& world, std::size_t arm,
                           const Eigen::VectorXd& goal, const TransitOptions& options = {});

}  // namespace artiplan::robot
