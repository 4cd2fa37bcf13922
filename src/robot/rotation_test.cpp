// Can the arms execute one rotation? plan_targets' candidates per link pose (cached), check_candidate per
// configuration.
#include "artiplan/robot/rotation_test.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "artiplan/robot/motion.hpp"
#include "robot/clock.hpp"

namespace artiplan::robot {

namespace {

using detail::Clock;
using detail::seconds_since;

long tenths_of_degree(double degrees) {
  return std::lround(articulated::normalize_degrees(degrees) * 10) % 3600;
}

}  // namespace

RotationTest::RotationTest(std::vector<Arm> arms, Scene scene, const CollisionGeometry& geometry,
                           articulated::ArticulatedObject object, TargetOptions targets, CollisionOptions collision)
    : arms_(std::move(arms)),
      scene_(std::move(scene)),
      object_(std::move(object)),
      targets_(std::move(targets)),
      checker_(std::make_unique<CollisionChecker>(geometry, arms_, scene_, object_, collision)) {
  targets_.accept = nullptr;
  targets_.all_infeasible = false;
  // Fewer random restarts than plan_targets makes: the restarts are drawn in a fixed sequence, so a grasp found
  // here is found there too (the same restart), and a refusal needs no analysis of why.
  targets_.ik.restarts = std::min<std::size_t>(targets_.ik.restarts, 12);
  targets_.ik.classify_failure = false;
}

RotationTest::~RotationTest() = default;

const RotationTest::Candidates& RotationTest::candidates(const std::vector<double>& before,
                                                         const articulated::Rotation& rotation) {
  // The candidates depend only on where j_i is and how l_{i-1} and l_i lie (the grasps, their spacing, the arc).
  articulated::ArticulatedObject placed = object_;
  if (scene_.object_base) placed.base = *scene_.object_base;
  const articulated::Point2 joint = articulated::chain_points(placed, before)[rotation.joint - 1];
  const std::size_t i = rotation.joint - 1;
  const auto key = std::make_tuple(rotation.joint, std::lround(joint.x * 1000), std::lround(joint.y * 1000),
                                   i > 0 ? tenths_of_degree(before[i - 1]) : -1L, tenths_of_degree(before[i]),
                                   rotation.direction, std::lround(rotation.angle_deg * 10));
  if (const auto found = candidates_.find(key); found != candidates_.end()) return found->second;

  ++statistics_.link_poses;
  const auto started = Clock::now();
  Candidates result;
  TargetOptions options = targets_;
  options.accept = [&result](const StepTargets& candidate, const std::vector<double>&) -> std::optional<ArmFailure> {
    result.feasible.push_back(candidate);
    ArmFailure collected;  // every candidate is only collected here: plan_targets goes on to the next
    collected.arm = candidate.rotating.arm;
    return collected;
  };
  articulated::DecodedStep step;
  step.rotation = rotation;
  step.action.action = rotation.direction > 0 ? "increase-angle" : "decrease-angle";
  step.absolute_after = articulated::apply_rotation(before, rotation);
  const TargetsResult planned = plan_targets(arms_, scene_, object_, before, {step}, options);
  if (result.feasible.empty() && !planned.infeasible.empty()) result.reason = planned.infeasible.front().describe();
  statistics_.kinematics_seconds += seconds_since(started);
  return candidates_.emplace(key, std::move(result)).first->second;
}

std::optional<std::string> RotationTest::evaluate(const std::vector<double>& before,
                                                  const articulated::Rotation& rotation) {
  const Candidates& found = candidates(before, rotation);
  if (found.feasible.empty()) return found.reason.empty() ? std::string("no arm assignment reaches it") : found.reason;
  const auto started = Clock::now();
  std::string reasons;
  for (const StepTargets& candidate : found.feasible) {
    ++statistics_.candidates;
    const std::optional<ArmFailure> failure = check_candidate(*checker_, arms_, scene_, targets_.ik, candidate, before);
    if (!failure) {
      statistics_.collision_seconds += seconds_since(started);
      return std::nullopt;
    }
    if (reasons.find(failure->arm + " arm " + failure->role) == std::string::npos)  // one reason per arm and role
      reasons += (reasons.empty() ? "" : "; ") + failure->describe();
  }
  statistics_.collision_seconds += seconds_since(started);
  return "every assignment collides: " + reasons;
}

std::optional<std::string> RotationTest::why_not(const std::vector<double>& before,
                                                 const articulated::Rotation& rotation) {
  ++statistics_.rotations;
  if (rotation.joint < 1 || rotation.joint > object_.num_links() || before.size() != object_.num_links())
    throw std::invalid_argument("rotation test: j" + std::to_string(rotation.joint) + " of a configuration of " +
                                std::to_string(before.size()) + " links, for an object of " +
                                std::to_string(object_.num_links()));
  std::vector<long> configuration;
  for (double angle : before) configuration.push_back(tenths_of_degree(angle));
  auto key = std::make_tuple(std::move(configuration), rotation.joint, rotation.direction,
                             std::lround(rotation.angle_deg * 10));
  if (const auto found = verdicts_.find(key); found != verdicts_.end()) {
    ++statistics_.cached;
    return found->second;
  }
  std::optional<std::string> verdict = evaluate(before, rotation);
  if (verdict) ++statistics_.not_executable;
  return verdicts_.emplace(std::move(key), std::move(verdict)).first->second;
}

bool RotationTest::operator()(const std::vector<double>& before, const articulated::Rotation& rotation) {
  return !why_not(before, rotation);
}

}  // namespace artiplan::robot
