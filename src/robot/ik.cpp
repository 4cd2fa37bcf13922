#include "artiplan/robot/ik.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

namespace artiplan::robot {

const char* to_string(IkStatus status) {
  switch (status) {
    case IkStatus::solved:
      return "solved";
    case IkStatus::out_of_reach:
      return "out of reach";
    case IkStatus::joint_limits:
      return "joint limits";
  }
  return "?";
}

double position_distance(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.translation() - b.translation()).norm();
}

double orientation_distance(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear() * b.linear().transpose()).angle();
}

namespace {

using Vector6 = Eigen::Matrix<double, 6, 1>;
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;

/// Uniform doubles from mt19937_64, whose output sequence the standard fixes (unlike the distributions), so
/// restarts are the same on every platform.
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  double uniform(double low, double high) {
    return low + (high - low) * static_cast<double>(engine_() >> 11) * 0x1.0p-53;
  }

 private:
  std::mt19937_64 engine_;
};

/// A configuration drawn uniformly over the joint ranges (within the limits when `limited`; ±π otherwise).
Eigen::VectorXd random_configuration(const KinematicChain& chain, Random& random, bool limited) {
  Eigen::VectorXd q(static_cast<Eigen::Index>(chain.dof()));
  for (std::size_t i = 0; i < chain.dof(); ++i) {
    const ChainJoint& joint = chain.joints[i];
    const bool bounded = limited && joint.limited();
    const double low = bounded ? joint.lower : -std::numbers::pi;
    const double high = bounded ? joint.upper : std::numbers::pi;
    q[static_cast<Eigen::Index>(i)] = random.uniform(low, high);
  }
  return q;
}

/// The 6-vector error of `current` against `target`: position, then weighted rotation vector (base frame).
Vector6 pose_error(const Eigen::Isometry3d& target, const Eigen::Isometry3d& current, double weight) {
  Vector6 error;
  error.head<3>() = target.translation() - current.translation();
  const Eigen::AngleAxisd rotation(target.linear() * current.linear().transpose());
  error.tail<3>() = weight * rotation.angle() * rotation.axis();
  return error;
}

struct Attempt {
  Eigen::VectorXd q;
  double cost = std::numeric_limits<double>::infinity();
  double position_error = std::numeric_limits<double>::infinity();
  double orientation_error = std::numeric_limits<double>::infinity();
  bool converged = false;
};

class Solver {
 public:
  Solver(const KinematicChain& chain, const Eigen::Isometry3d& target, const IkOptions& options, bool limited)
      : chain_(chain), target_(target), options_(options), limited_(limited) {}

  /// One Levenberg–Marquardt descent from q0.
  Attempt descend(const Eigen::VectorXd& q0) {
    const auto n = static_cast<Eigen::Index>(chain_.dof());
    Attempt current;
    current.q = limited_ ? chain_.clamped(q0) : q0;
    Vector6 error = evaluate(current, jacobian_);
    double damping = 1e-3;
    Eigen::MatrixXd normal(n, n);
    for (int iteration = 0; iteration < options_.max_iterations && !current.converged; ++iteration) {
      weighted_ = jacobian_;
      weighted_.bottomRows<3>() *= options_.orientation_weight;
      normal.noalias() = weighted_.transpose() * weighted_;
      normal.diagonal().array() += damping;
      const Eigen::VectorXd step = normal.ldlt().solve(weighted_.transpose() * error);
      Attempt trial;
      trial.q = current.q + step;
      if (limited_) trial.q = chain_.clamped(trial.q);
      const Vector6 trial_error = evaluate(trial, trial_jacobian_);
      if (trial.cost < current.cost) {
        current = std::move(trial);
        error = trial_error;
        jacobian_.swap(trial_jacobian_);
        damping = std::max(damping * 0.3, 1e-9);
      } else {
        damping *= 5;
        if (damping > 1e6) break;  // a local minimum (or stuck against a limit): give up, restart elsewhere
      }
    }
    return current;
  }

 private:
  Vector6 evaluate(Attempt& attempt, Jacobian& jacobian) const {
    const Eigen::Isometry3d pose = forward_kinematics(chain_, attempt.q, jacobian);
    const Vector6 error = pose_error(target_, pose, options_.orientation_weight);
    attempt.cost = error.squaredNorm();
    attempt.position_error = error.head<3>().norm();
    attempt.orientation_error = error.tail<3>().norm() / options_.orientation_weight;
    attempt.converged = attempt.position_error <= options_.position_tolerance &&
                        attempt.orientation_error <= options_.orientation_tolerance;
    return error;
  }

  const KinematicChain& chain_;
  const Eigen::Isometry3d& target_;
  const IkOptions& options_;
  bool limited_;
  Jacobian jacobian_, trial_jacobian_, weighted_;
};

/// The seeded descent, then restarts until one converges. Returns the best attempt and how many were made.
std::pair<Attempt, int> search(const KinematicChain& chain, const Eigen::Isometry3d& target,
                               const Eigen::VectorXd& seed, const IkOptions& options, bool limited) {
  Solver solver(chain, target, options, limited);
  Random random(options.random_seed);
  Attempt best = solver.descend(seed);
  int attempts = 1;
  for (int restart = 0; restart < options.restarts && !best.converged; ++restart) {
    Attempt attempt = solver.descend(random_configuration(chain, random, limited));
    ++attempts;
    if (attempt.converged || attempt.cost < best.cost) best = std::move(attempt);
  }
  return {std::move(best), attempts};
}

}  // namespace

IkResult solve_ik(const KinematicChain& chain, const Eigen::Isometry3d& target, const Eigen::VectorXd& seed,
                  const IkOptions& options) {
  IkResult result;
  const Eigen::VectorXd start = chain.clamped(seed);
  // Farther from the first joint than the chain can stretch: no need to iterate.
  const double distance = (target.translation() - chain.joints.front().origin.translation()).norm();
  if (distance > reach_bound(chain) + options.position_tolerance) {
    result.status = IkStatus::out_of_reach;
    result.q = start;
    const Eigen::Isometry3d pose = forward_kinematics(chain, start);
    result.position_error = position_distance(target, pose);
    result.orientation_error = orientation_distance(target, pose);
    return result;
  }
  auto [best, attempts] = search(chain, target, start, options, true);
  result.q = std::move(best.q);
  result.position_error = best.position_error;
  result.orientation_error = best.orientation_error;
  result.attempts = attempts;
  if (best.converged) {
    result.status = IkStatus::solved;
    return result;
  }
  result.status = IkStatus::out_of_reach;
  if (options.classify_failure && search(chain, target, start, options, false).first.converged)
    result.status = IkStatus::joint_limits;
  return result;
}

std::vector<Eigen::VectorXd> spread_configurations(const KinematicChain& chain, std::size_t count, std::uint64_t seed) {
  Random random(seed);
  std::vector<Eigen::VectorXd> configurations;
  for (std::size_t k = 0; k < count; ++k) configurations.push_back(random_configuration(chain, random, true));
  return configurations;
}

}  // namespace artiplan::robot
