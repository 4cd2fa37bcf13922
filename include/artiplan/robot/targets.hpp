#pragma once
// From a decoded plan to joint targets for a two-armed robot. For every rotation of joint j_i one arm holds
// the link on the still side (l_{i-1}) and the other grasps the link on the moving side (l_i) at its midpoint
// and carries it round the joint in small steps, its gripper pointing down and its yaw turning with the link.
// Both arm assignments (and both gripper yaws, which are equivalent for a parallel gripper) are tried; the
// feasible one with the least joint motion wins. See docs/robot.md for the design and the JSON schema.

#include <Eigen/Geometry>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "artiplan/articulated/decoding.hpp"
#include "artiplan/articulated/object.hpp"
#include "artiplan/robot/chain.hpp"
#include "artiplan/robot/ik.hpp"
#include "artiplan/robot/scene.hpp"
#include "artiplan/robot/urdf.hpp"

namespace artiplan::robot {

/// An arm ready for planning: its chain and where it starts.
struct Arm {
  std::string name;
  KinematicChain chain;
  Eigen::VectorXd start;
  Eigen::VectorXd park;     ///< out of the other arm's way (the scene's `park`, else `start`)
  double jaw_closed = 0.0;  ///< m between the finger pads, closed (from the scene's ArmSpec)
  double jaw_open = 1.0;    ///< m, open
};

/// The scene's two arms built from a robot model. Throws RobotModelError (bad link) or SceneError (a start
/// value for a joint the chain does not have, or outside its limits).
std::vector<Arm> make_arms(const RobotModel& model, const Scene& scene);

/// A gripper pose in the robot base frame.
struct GripperPose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< metres
  double yaw_deg = 0;  ///< heading of the gripper's x axis (the jaw's long side) in the base xy plane, (-180, 180]
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};
/// The pose of an arm's tip for joint values q (what targets.json reports: poses are always FK of the angles).
GripperPose gripper_pose(const KinematicChain& chain, const Eigen::VectorXd& q);
/// The top-down grasp pose: tool z pointing straight down, tool x along `yaw_deg`.
Eigen::Isometry3d top_down_pose(const Eigen::Vector3d& position, double yaw_deg);

enum class WaypointKind { pre_grasp, grasp, arc, release, retreat };
const char* to_string(WaypointKind kind);

struct Waypoint {
  WaypointKind kind = WaypointKind::grasp;
  bool gripper_closed = false;  ///< the gripper's state while at this waypoint
  GripperPose pose;
  Eigen::VectorXd q;
};

struct HoldTarget {
  std::string arm;
  std::size_t link = 0;  ///< 1-based l_i held; 0 when the rotated joint is j1 (the still side is the table)
  bool holds = false;    ///< false for j1: the arm waits at its park pose (Arm::park), out of the way
  double along = 0.5;    ///< where on the link: fraction of its length from its first joint (0.5: the midpoint)
  GripperPose pose;
  Eigen::VectorXd q;
};

struct RotateTarget {
  std::string arm;
  std::size_t link = 0;  ///< 1-based l_i: the link right after the rotated joint
  double along = 0.5;    ///< where on the link: fraction of its length from the rotated joint
  std::vector<Waypoint> waypoints;
};

struct StepTargets {
  std::size_t index = 0;  ///< 1-based step of the plan
  plan::PlanStep action;
  articulated::Rotation rotation;
  HoldTarget holding;
  RotateTarget rotating;
  double joint_motion = 0;  ///< rad, summed over both arms and every waypoint (the quantity minimised)
};

/// Why an arm cannot do its part: the IK verdicts, a jump in a grasped motion, a collision at a waypoint (found by
/// TargetOptions::accept), or a link its gripper cannot take (narrower than the closed jaws, wider than the open).
enum class FailureReason { out_of_reach, joint_limits, discontinuity, collision, too_narrow, too_wide };
const char* to_string(FailureReason reason);

struct ArmFailure {
  std::string arm;
  std::string role;  ///< "holding" or "rotating"
  std::size_t link = 0;
  WaypointKind waypoint = WaypointKind::grasp;
  std::size_t waypoint_index = 0;                      ///< 0-based among the role's waypoints (0 for holding)
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< the target pose that failed (base frame)
  double yaw_deg = 0;
  FailureReason reason = FailureReason::out_of_reach;
  std::string detail;  ///< more about the reason (the colliding pair, the widths), may be empty
  [[nodiscard]] std::string describe() const;
};

struct InfeasibleStep {
  std::size_t index = 0;
  plan::PlanStep action;
  articulated::Rotation rotation;
  std::vector<ArmFailure> failures;  ///< one per arm assignment tried
  /// When no assignment can work at all, why (e.g. the links too short for two grippers); else empty.
  std::string reason;
  [[nodiscard]] std::string describe() const;
};

struct TargetOptions {
  bool all_infeasible = false;  ///< go on past an infeasible step to list every one (else stop at the first)
  IkOptions ik;
  /// When set, asked about every assignment that the kinematics allow, with the object's absolute orientations
  /// before the step: a returned reason (e.g. a collision at a waypoint) rejects it, and the other is tried.
  std::function<std::optional<ArmFailure>(const StepTargets& candidate, const std::vector<double>& before)> accept;
};

struct TargetsResult {
  std::vector<std::string> arm_names;
  std::vector<std::vector<std::string>> joint_names;  ///< per arm
  std::vector<Eigen::VectorXd> start;                 ///< per arm
  articulated::Pose2 object_base;                     ///< the object's base pose used (table frame)
  std::vector<StepTargets> steps;
  std::vector<InfeasibleStep> infeasible;
  [[nodiscard]] bool feasible() const { return infeasible.empty(); }
};

/// Where link l_`link` (1-based) has its midpoint, and its heading, in the robot base frame, for absolute
/// orientations `absolute` (degrees, l1..ln) of `object` placed by `scene`. The point is at grasp height.
struct LinkGrasp {
  Eigen::Vector3d position;
  double heading_deg;
};
/// `along` moves the point along the link: the fraction of its length from its first joint (0.5, the midpoint).
LinkGrasp link_grasp(const Scene& scene, const articulated::ArticulatedObject& object,
                     const std::vector<double>& absolute, std::size_t link, double along = 0.5);

/// Where two grippers grasp the links on both sides of joint j_`joint` (≥ 2) so that they stay at least
/// scene.grasp.min_separation apart during `rotation` from `before`: on the midpoints when that is enough, else held
/// off the midpoints towards the far ends of the links (at most to end_margin from them). Nothing when even that is
/// not enough: the links are too short for two grippers. (holder along l_{joint-1}, rotator along l_joint).
struct GraspSpacing {
  double holder_along = 0.5;
  double rotator_along = 0.5;
  double closest = 0;  ///< m, the least distance between the grasp points during the turn
};
std::optional<GraspSpacing> space_grasps(const Scene& scene, const articulated::ArticulatedObject& object,
                                         const std::vector<double>& before, const articulated::Rotation& rotation,
                                         double* best_closest = nullptr);

/// Plans every step. `object` is the object description's object (the scene's object_base, when given,
/// replaces its base pose); `initial_absolute` the orientations before the first step.
/// Throws std::invalid_argument when the steps do not fit the object (joint beyond the last link).
TargetsResult plan_targets(const std::vector<Arm>& arms, const Scene& scene,
                           const articulated::ArticulatedObject& object, const std::vector<double>& initial_absolute,
                           const std::vector<articulated::DecodedStep>& steps, const TargetOptions& options = {});

/// targets.json (schema in docs/robot.md).
std::string write_targets(const TargetsResult& result, const std::string& robot_name);

}  // namespace artiplan::robot
