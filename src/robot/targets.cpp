// Plan steps to joint targets: the arm assignment, the waypoints and their IK.
#include "artiplan/robot/targets.hpp"

#include <algorithm>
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

/// IK for a grasped move from `previous` (the solution for the last goal) to `goal`, keeping the arm on its branch:
/// first seeded directly; when that fails or jumps, by continuation — the pose interpolated from the last goal in
/// small steps, each seeded from the one before and without random restarts (which would change branch).
std::optional<FailureReason> continue_to(const Arm& arm, const Eigen::VectorXd& previous, const WaypointGoal& last,
                                         const WaypointGoal& goal, const Scene& scene, const IkOptions& ik,
                                         Eigen::VectorXd& solution) {
  const IkResult direct = solve_ik(arm.chain, top_down_pose(goal.position, goal.yaw_deg), previous, ik);
  const double limit = scene.grasp.max_joint_step;
  if (direct.ok() && (direct.q - previous).cwiseAbs().maxCoeff() <= limit) {
    solution = direct.q;
    return std::nullopt;
  }
  IkOptions local = ik;
  local.restarts = 0;
  local.classify_failure = false;
  constexpr int substeps = 8;
  Eigen::VectorXd q = previous;
  bool ok = true;
  for (int k = 1; k <= substeps && ok; ++k) {
    const double t = static_cast<double>(k) / substeps;
    const Eigen::Vector3d position = (1 - t) * last.position + t * goal.position;
    const double yaw = (1 - t) * last.yaw_deg + t * goal.yaw_deg;
    const IkResult step = solve_ik(arm.chain, top_down_pose(position, yaw), q, local);
    ok = step.ok();
    if (ok) q = step.q;
  }
  if (ok && (q - previous).cwiseAbs().maxCoeff() <= limit) {
    solution = q;
    return std::nullopt;
  }
  if (!direct.ok()) return reason_of(direct.status);
  return FailureReason::discontinuity;
}

/// IK along the goals from the configuration `entry` that reaches the first one (the move there is a free
/// transit); after it, every move is grasped and must stay continuous (no joint changing by more than
/// max_joint_step between goals).
ArmPlan follow_from(const Arm& arm, const Eigen::VectorXd& from, const Eigen::VectorXd& entry,
                    const std::vector<WaypointGoal>& goals, const Scene& scene, const IkOptions& ik,
                    const std::string& role, std::size_t link) {
  ArmPlan plan;
  plan.motion = (entry - from).cwiseAbs().sum();
  plan.waypoints.push_back(Waypoint{goals[0].kind, goals[0].closed, gripper_pose(arm.chain, entry), entry});
  plan.progress = 1;
  Eigen::VectorXd previous = entry;
  for (std::size_t i = 1; i < goals.size(); ++i) {
    const WaypointGoal& goal = goals[i];
    Eigen::VectorXd q;
    if (const std::optional<FailureReason> reason = continue_to(arm, previous, goals[i - 1], goal, scene, ik, q)) {
      plan.failure = ArmFailure{arm.name, role, link, goal.kind, i, goal.position, goal.yaw_deg, *reason, {}};
      return plan;
    }
    plan.motion += (q - previous).cwiseAbs().sum();
    plan.waypoints.push_back(Waypoint{goal.kind, goal.closed, gripper_pose(arm.chain, q), q});
    previous = q;
    plan.progress = i + 1;
  }
  plan.ok = true;
  return plan;
}

/// Configurations reaching the first goal: the solution seeded from `from` first, then, nearest to `from` first,
/// those seeded from the arm's start and from a few spread-out configurations. An arm can reach a grasp in several ways
/// (elbow up or down, wrist flipped), and only some of them can then follow the whole arc without reconfiguring.
std::vector<Eigen::VectorXd> entry_configurations(const Arm& arm, const Eigen::VectorXd& from, const WaypointGoal& goal,
                                                  const IkOptions& ik, IkStatus& first_status) {
  const Eigen::Isometry3d target = top_down_pose(goal.position, goal.yaw_deg);
  std::vector<Eigen::VectorXd> seeds{from, arm.start};
  constexpr std::size_t spread_seeds = 6;
  for (Eigen::VectorXd& seed : spread_configurations(arm.chain, spread_seeds, ik.random_seed ^ 0x9e3779b97f4a7c15ULL))
    seeds.push_back(std::move(seed));
  std::vector<Eigen::VectorXd> entries;
  IkOptions quick = ik;
  for (std::size_t k = 0; k < seeds.size(); ++k) {
    if (k > 0) {  // the extra seeds only look for other branches: no restarts, no failure analysis
      quick.restarts = 0;
      quick.classify_failure = false;
    }
    const IkResult result = solve_ik(arm.chain, target, seeds[k], quick);
    if (k == 0) first_status = result.status;
    if (!result.ok()) continue;
    const bool known = std::any_of(entries.begin(), entries.end(), [&](const Eigen::VectorXd& q) {
      return (q - result.q).cwiseAbs().maxCoeff() < 0.05;
    });
    if (!known) entries.push_back(result.q);
  }
  std::stable_sort(entries.begin() + (entries.empty() ? 0 : 1), entries.end(),
                   [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
                     return (a - from).cwiseAbs().sum() < (b - from).cwiseAbs().sum();
                   });
  return entries;
}

/// The arm through all goals: the first entry configuration whose continuation succeeds (or, when none does, the
/// attempt that got furthest, for the report).
ArmPlan follow(const Arm& arm, const Eigen::VectorXd& from, const std::vector<WaypointGoal>& goals, const Scene& scene,
               const IkOptions& ik, const std::string& role, std::size_t link) {
  IkStatus status = IkStatus::out_of_reach;
  const std::vector<Eigen::VectorXd> entries = entry_configurations(arm, from, goals.front(), ik, status);
  ArmPlan best;
  best.failure =
      ArmFailure{arm.name,          role, link, goals.front().kind, 0, goals.front().position, goals.front().yaw_deg,
                 reason_of(status), {}};
  for (const Eigen::VectorXd& entry : entries) {
    ArmPlan plan = follow_from(arm, from, entry, goals, scene, ik, role, link);
    if (plan.ok) return plan;
    if (plan.progress > best.progress) best = std::move(plan);
  }
  return best;
}

/// A parallel gripper grasps a bar equally well at yaw and yaw + 180°: try both, keep the feasible one with
/// less motion first. Returns the feasible ones, least motion first, or, when neither works, the one that got
/// further, for the report.
template <typename MakeGoals>
std::vector<ArmPlan> both_yaws(const Arm& arm, const Eigen::VectorXd& from, MakeGoals make_goals, const Scene& scene,
                               const IkOptions& ik, const std::string& role, std::size_t link) {
  std::vector<ArmPlan> feasible;
  std::optional<ArmPlan> furthest;
  for (const double flip : {0.0, 180.0}) {
    ArmPlan plan = follow(arm, from, make_goals(flip), scene, ik, role, link);
    if (plan.ok)
      feasible.push_back(std::move(plan));
    else if (!furthest || plan.progress > furthest->progress)
      furthest = std::move(plan);
  }
  if (feasible.empty()) return {std::move(*furthest)};
  std::stable_sort(feasible.begin(), feasible.end(),
                   [](const ArmPlan& a, const ArmPlan& b) { return a.motion < b.motion; });
  return feasible;
}

/// The rotating arm's goals for turning link l_joint about j_joint from `before`.
std::vector<WaypointGoal> rotation_goals(const Scene& scene, const articulated::ArticulatedObject& object,
                                         const std::vector<double>& before, const articulated::Rotation& rotation,
                                         double flip, double along) {
  const std::size_t link = rotation.joint;
  const LinkGrasp start = link_grasp(scene, object, before, link, along);
  const Eigen::Vector3d up(0, 0, scene.grasp.approach_height);
  const double yaw0 = start.heading_deg + flip;
  std::vector<WaypointGoal> goals;
  goals.push_back({WaypointKind::pre_grasp, false, start.position + up, yaw0});
  goals.push_back({WaypointKind::grasp, true, start.position, yaw0});
  const auto arcs = std::max<std::size_t>(
      1, static_cast<std::size_t>(std::ceil(rotation.angle_deg / scene.grasp.arc_step_deg - 1e-9)));
  Eigen::Vector3d last = start.position;
  double last_yaw = yaw0;
  for (std::size_t k = 1; k <= arcs; ++k) {
    articulated::Rotation part = rotation;
    part.angle_deg = rotation.angle_deg * static_cast<double>(k) / static_cast<double>(arcs);
    last = link_grasp(scene, object, articulated::apply_rotation(before, part), link, along).position;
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

}  // namespace

std::string ArmFailure::describe() const {
  std::ostringstream text;
  text.setf(std::ios::fixed);
  text.precision(1);
  text << arm << " arm " << role << " l" << link << ": " << to_string(waypoint);
  if (waypoint == WaypointKind::arc) text << " waypoint " << waypoint_index;
  text << " at " << format_position(position) << " yaw " << yaw_deg << " deg: " << to_string(reason);
  if (!detail.empty()) text << " (" << detail << ")";
  return text.str();
}

std::string InfeasibleStep::describe() const {
  std::ostringstream text;
  text << "step " << index << " " << action.str() << " (j" << rotation.joint << " "
       << (rotation.direction > 0 ? "+" : "-") << rotation.angle_deg << " deg): ";
  if (!reason.empty()) {
    text << reason;
    return text.str();
  }
  text << "no arm assignment reaches it";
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
    InfeasibleStep infeasible{s + 1, step.action, rotation, {}, {}};
    // Two grippers next to one joint need room: off the midpoints if necessary, else the step cannot be done.
    GraspSpacing spacing;
    if (held_link > 0) {
      double closest = 0;
      if (const std::optional<GraspSpacing> found = space_grasps(scene, object, before, rotation, &closest)) {
        spacing = *found;
      } else {
        std::ostringstream why;
        why.setf(std::ios::fixed);
        why.precision(3);
        why << "the object is too small to be turned by two hands: links l" << held_link << " ("
            << object.link_lengths[held_link - 1] << " m) and l" << rotation.joint << " ("
            << object.link_lengths[rotation.joint - 1] << " m) put the two grasps at best " << closest
            << " m apart during the turn, and the grippers need " << scene.grasp.min_separation << " m";
        infeasible.reason = why.str();
        result.infeasible.push_back(std::move(infeasible));
        if (!options.all_infeasible) break;
        before = step.absolute_after.size() == before.size() ? step.absolute_after
                                                             : articulated::apply_rotation(before, rotation);
        continue;
      }
    }
    // A link the jaws cannot take: narrower than closed, or wider than open less 2 mm of play.
    const auto jaw_failure = [&](const Arm& arm, const std::string& role, std::size_t link,
                                 const LinkGrasp& grasp) -> std::optional<ArmFailure> {
      const double width = scene.links.width;
      std::ostringstream detail;
      detail.precision(4);
      if (width < arm.jaw_closed) {
        detail << "link " << width << " m, closed jaws " << arm.jaw_closed << " m";
        return ArmFailure{arm.name,
                          role,
                          link,
                          WaypointKind::grasp,
                          0,
                          grasp.position,
                          grasp.heading_deg,
                          FailureReason::too_narrow,
                          detail.str()};
      }
      if (width > arm.jaw_open - 0.002) {
        detail << "link " << width << " m, open jaws " << arm.jaw_open << " m";
        return ArmFailure{
            arm.name,    role, link, WaypointKind::grasp, 0, grasp.position, grasp.heading_deg, FailureReason::too_wide,
            detail.str()};
      }
      return std::nullopt;
    };
    for (std::size_t holder = 0; holder < 2; ++holder) {
      const std::size_t rotator = 1 - holder;
      // For j1 nothing is held: the other arm waits at its park pose, out of the way.
      HoldTarget hold{arms[holder].name,    held_link, held_link > 0,
                      spacing.holder_along, {},        held_link > 0 ? current[holder] : arms[holder].park};
      if (held_link > 0) {
        if (auto failure = jaw_failure(arms[holder], "holding", held_link,
                                       link_grasp(scene, object, before, held_link, spacing.holder_along))) {
          infeasible.failures.push_back(std::move(*failure));
          continue;
        }
      }
      if (auto failure = jaw_failure(arms[rotator], "rotating", rotation.joint,
                                     link_grasp(scene, object, before, rotation.joint, spacing.rotator_along))) {
        infeasible.failures.push_back(std::move(*failure));
        continue;
      }
      // Each arm's feasible grasps (both yaws), combined, least motion first; the first one accepted counts. The
      // IK is seeded from where the arms are; when none of those is accepted, from where they started, so that a
      // step found executable from the start poses (robot::RotationTest) stays executable whatever came before.
      std::optional<ArmFailure> kinematic, rejected;
      bool accepted = false;
      const bool moved =
          !current[holder].isApprox(arms[holder].start) || !current[rotator].isApprox(arms[rotator].start);
      for (int seeding = 0; seeding < (moved ? 2 : 1) && !accepted; ++seeding) {
        const Eigen::VectorXd& hold_from = seeding == 0 ? current[holder] : arms[holder].start;
        const Eigen::VectorXd& turn_from = seeding == 0 ? current[rotator] : arms[rotator].start;
        std::vector<std::pair<HoldTarget, double>> holds;
        if (held_link > 0) {
          const LinkGrasp grasp = link_grasp(scene, object, before, held_link, spacing.holder_along);
          const std::vector<ArmPlan> plans = both_yaws(
              arms[holder], hold_from,
              [&](double flip) {
                return std::vector<WaypointGoal>{{WaypointKind::grasp, true, grasp.position, grasp.heading_deg + flip}};
              },
              scene, options.ik, "holding", held_link);
          if (!plans.front().ok) {
            if (!kinematic) kinematic = plans.front().failure;
            continue;
          }
          for (const ArmPlan& plan : plans) {
            HoldTarget held = hold;
            held.pose = plan.waypoints.front().pose;
            held.q = plan.waypoints.front().q;
            holds.emplace_back(held, plan.motion + (hold_from - current[holder]).cwiseAbs().sum());
          }
        } else {
          hold.pose = gripper_pose(arms[holder].chain, hold.q);
          holds.emplace_back(hold, (hold.q - current[holder]).cwiseAbs().sum());
        }
        const std::vector<ArmPlan> turns = both_yaws(
            arms[rotator], turn_from,
            [&](double flip) { return rotation_goals(scene, object, before, rotation, flip, spacing.rotator_along); },
            scene, options.ik, "rotating", rotation.joint);
        if (!turns.front().ok) {
          if (!kinematic) kinematic = turns.front().failure;
          continue;
        }
        std::vector<StepTargets> candidates;
        for (const auto& [held, hold_motion] : holds)
          for (const ArmPlan& turn : turns)
            candidates.push_back(
                StepTargets{s + 1, step.action, rotation, held,
                            RotateTarget{arms[rotator].name, rotation.joint, spacing.rotator_along, turn.waypoints},
                            hold_motion + turn.motion + (turn_from - current[rotator]).cwiseAbs().sum()});
        std::stable_sort(candidates.begin(), candidates.end(),
                         [](const StepTargets& a, const StepTargets& b) { return a.joint_motion < b.joint_motion; });
        for (StepTargets& candidate : candidates) {
          if (options.accept) {
            if (std::optional<ArmFailure> failure = options.accept(candidate, before)) {
              if (!rejected) rejected = std::move(failure);
              continue;
            }
          }
          if (!best || candidate.joint_motion < best->joint_motion) best = std::move(candidate);
          accepted = true;
          break;
        }
      }
      if (accepted) continue;
      if (rejected) {
        infeasible.failures.push_back(std::move(*rejected));
      } else if (kinematic) {
        infeasible.failures.push_back(std::move(*kinematic));
      }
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
