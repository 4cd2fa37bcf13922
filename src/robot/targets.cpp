// Plan steps to joint targets: the arm assignment, the waypoints and their IK.
#include "artiplan/robot/targets.hpp"

#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace artiplan::robot {

namespace {

/// A pose an arm has to reach, before IK.
struct WaypointGoal {
  WaypointKind kind;
  bool closed;
  Eigen::Vector3d position;
  double yaw_deg;
};

/// The outcome of running one arm through a list of goals.
struct ArmPlan {
  bool ok = false;
  std::vector<Waypoint> waypoints;
  double motion = 0;         ///< summed |Δq| (L1), from the arm's current configuration on
  std::size_t progress = 0;  ///< goals reached before the failure
  ArmFailure failure;
};

FailureReason reason_of(IkStatus status) {
  return status == IkStatus::joint_limits ? FailureReason::joint_limits : FailureReason::out_of_reach;
}

/// IK along the goals, each seeded from the previous solution. The move to the first goal is a free transit;
/// after it, any joint changing by more than max_joint_step between goals is a discontinuity.
ArmPlan follow(const Arm& arm, const Eigen::VectorXd& from, const std::vector<WaypointGoal>& goals,
               const Scene& scene, const IkOptions& ik, const std::string& role, std::size_t link) {
  ArmPlan plan;
  Eigen::VectorXd previous = from;
  for (std::size_t i = 0; i < goals.size(); ++i) {
    const WaypointGoal& goal = goals[i];
    const IkResult solution = solve_ik(arm.chain, top_down_pose(goal.position, goal.yaw_deg), previous, ik);
    std::optional<FailureReason> reason;
    if (!solution.ok())
      reason = reason_of(solution.status);
    else if (i > 0 && (solution.q - previous).cwiseAbs().maxCoeff() > scene.grasp.max_joint_step)
      reason = FailureReason::discontinuity;
    if (reason) {
      plan.failure = ArmFailure{arm.name, role, link, goal.kind, i, goal.position, goal.yaw_deg, *reason};
      return plan;
    }
    plan.motion += (solution.q - previous).cwiseAbs().sum();
    plan.waypoints.push_back(Waypoint{goal.kind, goal.closed, gripper_pose(arm.chain, solution.q), solution.q});
    previous = solution.q;
    plan.progress = i + 1;
  }
  plan.ok = true;
  return plan;
}

/// A parallel gripper grasps a bar equally well at yaw and yaw + 180°: try both, keep the feasible one with
/// less motion (or, when neither works, the one that got further, for the report).
template <typename MakeGoals>
ArmPlan best_of_both_yaws(const Arm& arm, const Eigen::VectorXd& from, MakeGoals make_goals, const Scene& scene,
                          const IkOptions& ik, const std::string& role, std::size_t link) {
  std::optional<ArmPlan> best;
  for (const double flip : {0.0, 180.0}) {
    ArmPlan plan = follow(arm, from, make_goals(flip), scene, ik, role, link);
    const bool better = !best || (plan.ok && (!best->ok || plan.motion < best->motion)) ||
                        (!plan.ok && !best->ok && plan.progress > best->progress);
    if (better) best = std::move(plan);
  }
  return std::move(*best);
}

/// The rotating arm's goals for turning link l_joint about j_joint from `before`.
std::vector<WaypointGoal> rotation_goals(const Scene& scene, const articulated::ArticulatedObject& object,
                                         const std::vector<double>& before, const articulated::Rotation& rotation,
                                         double flip) {
  const std::size_t link = rotation.joint;
  const LinkGrasp start = link_grasp(scene, object, before, link);
  const Eigen::Vector3d up(0, 0, scene.grasp.approach_height);
  const double yaw0 = start.heading_deg + flip;
  std::vector<WaypointGoal> goals;
  goals.push_back({WaypointKind::pre_grasp, false, start.position + up, yaw0});
  goals.push_back({WaypointKind::grasp, true, start.position, yaw0});
  const auto arcs = std::max<std::size_t>(1, static_cast<std::size_t>(
                                                 std::ceil(rotation.angle_deg / scene.grasp.arc_step_deg - 1e-9)));
  Eigen::Vector3d last = start.position;
  double last_yaw = yaw0;
  for (std::size_t k = 1; k <= arcs; ++k) {
    articulated::Rotation part = rotation;
    part.angle_deg = rotation.angle_deg * static_cast<double>(k) / static_cast<double>(arcs);
    last = link_grasp(scene, object, articulated::apply_rotation(before, part), link).position;
    last_yaw = yaw0 + rotation.direction * part.angle_deg;  // unwrapped: the gripper turns with the link
    goals.push_back({WaypointKind::arc, true, last, last_yaw});
  }
  goals.push_back({WaypointKind::release, false, last, last_yaw});
  goals.push_back({WaypointKind::retreat, false, last + up, last_yaw});
  return goals;
}

std::string format_position(const Eigen::Vector3d& p) {
  std::ostringstream text;
  text.setf(std::ios::fixed);
  text.precision(3);
  text << "(" << p.x() << ", " << p.y() << ", " << p.z() << ") m";
  return text.str();
}

std::string format_call(const articulated::ActionCall& call) {
  std::string text = "(" + call.name;
  for (const std::string& argument : call.arguments) text += " " + argument;
  return text + ")";
}

}  // namespace

std::string ArmFailure::describe() const {
  std::ostringstream text;
  text.setf(std::ios::fixed);
  text.precision(1);
  text << arm << " arm " << role << " l" << link << ": " << to_string(waypoint);
  if (waypoint == WaypointKind::arc) text << " waypoint " << waypoint_index;
  text << " at " << format_position(position) << " yaw " << yaw_deg << " deg: " << to_string(reason);
  return text.str();
}

std::string InfeasibleStep::describe() const {
  std::ostringstream text;
  text << "step " << index << " " << format_call(action) << " (j" << rotation.joint << " "
       << (rotation.direction > 0 ? "+" : "-") << rotation.angle_deg << " deg): no arm assignment reaches it";
  for (const ArmFailure& failure : failures) text << "; " << failure.describe();
  return text.str();
}

TargetsResult plan_targets(const std::vector<Arm>& arms, const Scene& scene,
                           const articulated::ArticulatedObject& object, const std::vector<double>& initial_absolute,
                           const std::vector<articulated::DecodedStep>& steps, const TargetOptions& options) {
  if (arms.size() != 2) throw std::invalid_argument("two arms are needed (one holds, one rotates)");
  if (initial_absolute.size() != object.num_links())
    throw std::invalid_argument("the problem has " + std::to_string(initial_absolute.size()) +
                                " links but the object description has " + std::to_string(object.num_links()));
  TargetsResult result;
  result.object_base = scene.object_base.value_or(object.base);
  std::vector<Eigen::VectorXd> current;
  for (const Arm& arm : arms) {
    result.arm_names.push_back(arm.name);
    result.joint_names.push_back(arm.chain.joint_names());
    result.start.push_back(arm.start);
    current.push_back(arm.start);
  }

  std::vector<double> before = initial_absolute;
  for (std::size_t s = 0; s < steps.size(); ++s) {
    const articulated::DecodedStep& step = steps[s];
    const articulated::Rotation& rotation = step.rotation;
    if (rotation.joint < 1 || rotation.joint > object.num_links())
      throw std::invalid_argument("step " + std::to_string(s + 1) + " rotates j" + std::to_string(rotation.joint) +
                                  " but the object has " + std::to_string(object.num_links()) + " joints");
    const std::size_t held_link = rotation.joint - 1;  // 0: the still side is the table itself

    std::optional<StepTargets> best;
    InfeasibleStep infeasible{s + 1, step.action, rotation, {}};
    for (std::size_t holder = 0; holder < 2; ++holder) {
      const std::size_t rotator = 1 - holder;
      HoldTarget hold{arms[holder].name, held_link, held_link > 0, {}, current[holder]};
      double motion = 0;
      bool hold_ok = true;
      if (held_link > 0) {
        const LinkGrasp grasp = link_grasp(scene, object, before, held_link);
        const ArmPlan plan = best_of_both_yaws(
            arms[holder], current[holder],
            [&](double flip) { return std::vector<WaypointGoal>{{WaypointKind::grasp, true, grasp.position,
                                                                 grasp.heading_deg + flip}}; },
            scene, options.ik, "holding", held_link);
        hold_ok = plan.ok;
        if (plan.ok) {
          hold.pose = plan.waypoints.front().pose;
          hold.q = plan.waypoints.front().q;
          motion += plan.motion;
        } else {
          infeasible.failures.push_back(plan.failure);
        }
      }
      if (held_link == 0) hold.pose = gripper_pose(arms[holder].chain, hold.q);  // parked where it is

      const ArmPlan turn = best_of_both_yaws(
          arms[rotator], current[rotator],
          [&](double flip) { return rotation_goals(scene, object, before, rotation, flip); }, scene, options.ik,
          "rotating", rotation.joint);
      if (!turn.ok) infeasible.failures.push_back(turn.failure);
      if (!hold_ok || !turn.ok) continue;
      motion += turn.motion;
      if (!best || motion < best->joint_motion)
        best = StepTargets{s + 1, step.action, rotation, hold,
                           RotateTarget{arms[rotator].name, rotation.joint, turn.waypoints}, motion};
    }

    if (best) {
      const std::size_t holder = best->holding.arm == arms[0].name ? 0 : 1;
      current[holder] = best->holding.q;
      current[1 - holder] = best->rotating.waypoints.back().q;
      result.steps.push_back(std::move(*best));
    } else {
      result.infeasible.push_back(std::move(infeasible));
      if (!options.all_infeasible) break;
    }
    before = step.absolute_after.size() == before.size() ? step.absolute_after
                                                         : articulated::apply_rotation(before, rotation);
  }
  return result;
}

}  // namespace artiplan::robot
