// Transit planning: straight segment, else OMPL RRT-Connect with the FCL checker, then shortcutting.
#include "artiplan/robot/transit.hpp"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <chrono>
#include <cmath>
#include <random>

namespace artiplan::robot {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

/// Uniform doubles in [0, 1) from the engine's raw bits (the standard fixes mt19937_64's output, not the
/// distributions'), so the samples are the same on every platform.
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double low, double high) { return low + (high - low) * uniform(); }
  std::size_t index(std::size_t count) { return static_cast<std::size_t>(uniform() * static_cast<double>(count)); }

 private:
  std::mt19937_64 engine_;
};

/// OMPL's state sampler with our seeded generator instead of OMPL's global one.
class SeededSampler : public ob::StateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint64_t seed) : ob::StateSampler(space), random_(seed) {}
  void sampleUniform(ob::State* state) override {
    const auto* space = space_->as<ob::RealVectorStateSpace>();
    const ob::RealVectorBounds& bounds = space->getBounds();
    auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
    for (unsigned i = 0; i < space->getDimension(); ++i) values[i] = random_.uniform(bounds.low[i], bounds.high[i]);
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    const auto* space = space_->as<ob::RealVectorStateSpace>();
    const ob::RealVectorBounds& bounds = space->getBounds();
    auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
    const auto* centre = near->as<ob::RealVectorStateSpace::StateType>()->values;
    for (unsigned i = 0; i < space->getDimension(); ++i)
      values[i] =
          std::clamp(random_.uniform(centre[i] - distance, centre[i] + distance), bounds.low[i], bounds.high[i]);
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double deviation) override {
    sampleUniformNear(state, mean, 2 * deviation);  // not used by RRT-Connect
  }

 private:
  Random random_;
};

Eigen::VectorXd to_vector(const ob::State* state, std::size_t dof) {
  const auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
  Eigen::VectorXd q(static_cast<Eigen::Index>(dof));
  for (std::size_t i = 0; i < dof; ++i) q[static_cast<Eigen::Index>(i)] = values[i];
  return q;
}

/// Checks one arm's configurations against the frozen rest of the world.
class ArmWorld {
 public:
  ArmWorld(const CollisionChecker& checker, const WorldState& world, std::size_t arm)
      : checker_(checker), world_(world), arm_(arm) {}
  [[nodiscard]] std::optional<Contact> state(const Eigen::VectorXd& q) const {
    WorldState w = world_;
    w.arms[arm_].q = q;
    return checker_.check(w);
  }
  [[nodiscard]] std::optional<Contact> segment(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                               double* fraction = nullptr) const {
    WorldState from = world_, to = world_;
    from.arms[arm_].q = a;
    to.arms[arm_].q = b;
    return checker_.check_motion(from, to, fraction);
  }

 private:
  const CollisionChecker& checker_;
  const WorldState& world_;
  std::size_t arm_;
};

class SegmentValidator : public ob::MotionValidator {
 public:
  SegmentValidator(const ob::SpaceInformationPtr& si, const ArmWorld& world, std::size_t dof)
      : ob::MotionValidator(si), world_(world), dof_(dof) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    return !world_.segment(to_vector(s1, dof_), to_vector(s2, dof_));
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last_valid) const override {
    double fraction = 1;
    const bool free = !world_.segment(to_vector(s1, dof_), to_vector(s2, dof_), &fraction);
    if (!free) {
      last_valid.second = std::max(0.0, fraction - 1e-3);
      if (last_valid.first != nullptr) si_->getStateSpace()->interpolate(s1, s2, last_valid.second, last_valid.first);
    }
    return free;
  }

 private:
  const ArmWorld& world_;
  std::size_t dof_;
};

/// Shortcutting: join two random path points by a straight segment when it is free, dropping those between;
/// then, from the start, jump to the farthest point reachable in a straight line.
void shortcut(std::vector<Eigen::VectorXd>& path, const ArmWorld& world, std::size_t attempts, Random& random) {
  for (std::size_t k = 0; k < attempts && path.size() > 2; ++k) {
    std::size_t i = random.index(path.size()), j = random.index(path.size());
    if (i > j) std::swap(i, j);
    if (j < i + 2) continue;
    if (!world.segment(path[i], path[j]))
      path.erase(path.begin() + static_cast<std::ptrdiff_t>(i + 1), path.begin() + static_cast<std::ptrdiff_t>(j));
  }
  std::vector<Eigen::VectorXd> greedy{path.front()};
  std::size_t at = 0;
  while (at + 1 < path.size()) {
    std::size_t next = at + 1;
    for (std::size_t j = path.size() - 1; j > at + 1; --j)
      if (!world.segment(path[at], path[j])) {
        next = j;
        break;
      }
    greedy.push_back(path[next]);
    at = next;
  }
  path = std::move(greedy);
}

}  // namespace

TransitResult plan_transit(const CollisionChecker& checker, const WorldState& world, std::size_t arm,
                           const Eigen::VectorXd& goal, const TransitOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  };
  TransitResult result;
  const ArmWorld arm_world(checker, world, arm);
  const Eigen::VectorXd start = world.arms.at(arm).q;
  if (const auto contact = arm_world.state(start)) {
    result.reason = "the start configuration collides: " + contact->describe();
    return result;
  }
  if (const auto contact = arm_world.state(goal)) {
    result.reason = "the goal configuration collides: " + contact->describe();
    return result;
  }
  const std::optional<Contact> straight = arm_world.segment(start, goal);
  if (!straight) {
    result.ok = result.straight = true;
    result.path = {start, goal};
    result.seconds = elapsed();
    return result;
  }

  const KinematicChain& chain = checker.arm(arm).chain;
  const std::size_t dof = chain.dof();
  auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(dof));
  ob::RealVectorBounds bounds(static_cast<unsigned>(dof));
  for (std::size_t j = 0; j < dof; ++j) {
    const bool limited = chain.joints[j].limited();
    bounds.setLow(static_cast<unsigned>(j), limited ? chain.joints[j].lower : -M_PI);
    bounds.setHigh(static_cast<unsigned>(j), limited ? chain.joints[j].upper : M_PI);
  }
  space->setBounds(bounds);
  const std::uint64_t seed = options.seed * 0x9e3779b97f4a7c15ULL + arm;
  space->setStateSamplerAllocator(
      [seed](const ob::StateSpace* s) -> ob::StateSamplerPtr { return std::make_shared<SeededSampler>(s, seed); });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&](const ob::State* state) { return !arm_world.state(to_vector(state, dof)); });
  si->setMotionValidator(std::make_shared<SegmentValidator>(si, arm_world, dof));
  si->setup();

  ob::ScopedState<ob::RealVectorStateSpace> from(space), to(space);
  for (std::size_t j = 0; j < dof; ++j) {
    from[static_cast<unsigned>(j)] = start[static_cast<Eigen::Index>(j)];
    to[static_cast<unsigned>(j)] = goal[static_cast<Eigen::Index>(j)];
  }
  auto problem = std::make_shared<ob::ProblemDefinition>(si);
  problem->setStartAndGoalStates(from, to);
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  auto planner = std::make_shared<og::RRTConnect>(si);
  planner->setRange(options.range);
  planner->setProblemDefinition(problem);
  planner->setNearestNeighbors<ompl::NearestNeighborsLinear>();  // GNAT's pivots are drawn from OMPL's own RNG
  planner->setup();
  std::size_t iterations = 0;
  const ob::PlannerTerminationCondition stop(
      [&] { return ++iterations > options.max_iterations || elapsed() > options.max_seconds; });
  const ob::PlannerStatus status = planner->solve(stop);
  result.iterations = std::min(iterations, options.max_iterations);
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    result.reason = "the straight segment collides (" + straight->describe() + ") and RRT-Connect found no path in " +
                    std::to_string(result.iterations) + " iterations" +
                    (elapsed() > options.max_seconds ? " (time budget reached)" : "");
    result.seconds = elapsed();
    return result;
  }
  auto& path = *problem->getSolutionPath()->as<og::PathGeometric>();
  for (const ob::State* state : path.getStates()) result.path.push_back(to_vector(state, dof));
  result.path.front() = start;
  result.path.back() = goal;
  Random random(seed ^ 0x5bd1e995ULL);
  shortcut(result.path, arm_world, options.shortcut_attempts, random);
  result.ok = true;
  result.seconds = elapsed();
  return result;
}

}  // namespace artiplan::robot
