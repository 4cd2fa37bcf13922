#pragma once
// Whether the arms can execute one rotation of the object: some arm assignment of plan_targets (the holder on
// l_{i-1}, the rotator carrying l_i round j_i, both gripper yaws) whose every waypoint and every segment between
// them — the sweep of the arc with the object turning along — is free of collisions (robot::check_candidate, the
// check plan_motions makes). What the planner's pruner asks (pipeline::arm_pruner). The kinematic candidates (IK
// along the arc) depend only on the poses of the two links next to the joint and are cached per link pose; verdicts
// are cached per configuration and rotation.

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "artiplan/articulated/object.hpp"
#include "artiplan/robot/collision.hpp"
#include "artiplan/robot/targets.hpp"

namespace artiplan::robot {

struct RotationTestStatistics {
  std::uint64_t rotations = 0;       ///< calls
  std::uint64_t cached = 0;          ///< answered from the verdict cache
  std::uint64_t link_poses = 0;      ///< link-pose keys whose candidates were computed (IK along the arc)
  std::uint64_t candidates = 0;      ///< candidates checked for collisions
  std::uint64_t not_executable = 0;  ///< rotations refused
  double kinematics_seconds = 0;     ///< in plan_targets
  double collision_seconds = 0;      ///< in check_candidate
};

class RotationTest {
 public:
  /// `targets` are the options plan_motions will use (its IK); the arms start from their start poses.
  RotationTest(std::vector<Arm> arms, Scene scene, const CollisionGeometry& geometry,
               articulated::ArticulatedObject object, TargetOptions targets = {}, CollisionOptions collision = {});
  ~RotationTest();
  RotationTest(const RotationTest&) = delete;
  RotationTest& operator=(const RotationTest&) = delete;

  /// Whether `rotation` from the configuration `before` (absolute orientations, degrees) can be executed.
  bool operator()(const std::vector<double>& before, const articulated::Rotation& rotation);
  /// Why not (the reasons of the assignments tried), or nothing when it can be executed.
  std::optional<std::string> why_not(const std::vector<double>& before, const articulated::Rotation& rotation);
  [[nodiscard]] const RotationTestStatistics& statistics() const { return statistics_; }

 private:
  struct Candidates {
    std::vector<StepTargets> feasible;  ///< kinematically feasible, in plan_targets' order
    std::string reason;                 ///< when there are none: why (from plan_targets)
  };
  const Candidates& candidates(const std::vector<double>& before, const articulated::Rotation& rotation);
  std::optional<std::string> evaluate(const std::vector<double>& before, const articulated::Rotation& rotation);

  std::vector<Arm> arms_;
  Scene scene_;
  articulated::ArticulatedObject object_;
  TargetOptions targets_;
  std::unique_ptr<CollisionChecker> checker_;
  // (joint, joint x, y in mm, heading of l_{i-1} and l_i in 0.1°, direction, angle in 0.1°)
  std::map<std::tuple<std::size_t, long, long, long, long, int, long>, Candidates> candidates_;
  std::map<std::tuple<std::vector<long>, std::size_t, int, long>, std::optional<std::string>> verdicts_;
  RotationTestStatistics statistics_;
};

}  // namespace artiplan::robot
