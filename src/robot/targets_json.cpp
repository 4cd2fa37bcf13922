// targets.json: the schema is documented in docs/robot.md.
#include <nlohmann/json.hpp>

#include "artiplan/robot/targets.hpp"

namespace artiplan::robot {

namespace {

using nlohmann::json;

json pose_json(const GripperPose& pose) {
  const Eigen::Quaterniond& q = pose.orientation;
  return {{"position", {pose.position.x(), pose.position.y(), pose.position.z()}},
          {"yaw_deg", pose.yaw_deg},
          {"quaternion_xyzw", {q.x(), q.y(), q.z(), q.w()}}};
}

json joints_json(const std::vector<std::string>& names, const Eigen::VectorXd& q) {
  json joints = json::object();
  for (std::size_t i = 0; i < names.size(); ++i) joints[names[i]] = q[static_cast<Eigen::Index>(i)];
  return joints;
}

json link_json(std::size_t link) {
  return link == 0 ? json(nullptr) : json("l" + std::to_string(link));
}

json failure_json(const ArmFailure& failure) {
  return {{"arm", failure.arm},
          {"role", failure.role},
          {"link", link_json(failure.link)},
          {"waypoint", to_string(failure.waypoint)},
          {"waypoint_index", failure.waypoint_index},
          {"position", {failure.position.x(), failure.position.y(), failure.position.z()}},
          {"yaw_deg", failure.yaw_deg},
          {"reason", to_string(failure.reason)},
          {"detail", failure.detail}};
}

}  // namespace

std::string write_targets(const TargetsResult& result, const std::string& robot_name) {
  const auto names_of = [&](const std::string& arm) -> const std::vector<std::string>& {
    return result.joint_names[arm == result.arm_names[0] ? 0 : 1];
  };
  json document;
  document["format"] = "artiplan-targets";
  document["version"] = 1;
  document["robot"] = robot_name;
  document["units"] = {{"position", "m"}, {"yaw", "deg"}, {"joints", "rad"}};
  document["object_base"] = {
      {"x", result.object_base.x}, {"y", result.object_base.y}, {"theta_deg", result.object_base.theta_deg}};
  document["arms"] = json::array();
  for (std::size_t a = 0; a < result.arm_names.size(); ++a)
    document["arms"].push_back({{"name", result.arm_names[a]},
                                {"joints", result.joint_names[a]},
                                {"start", joints_json(result.joint_names[a], result.start[a])}});
  document["steps"] = json::array();
  for (const StepTargets& step : result.steps) {
    json waypoints = json::array();
    for (const Waypoint& waypoint : step.rotating.waypoints)
      waypoints.push_back({{"kind", to_string(waypoint.kind)},
                           {"gripper", waypoint.gripper_closed ? "closed" : "open"},
                           {"pose", pose_json(waypoint.pose)},
                           {"joints", joints_json(names_of(step.rotating.arm), waypoint.q)}});
    document["steps"].push_back({{"step", step.index},
                                 {"action", step.action.action},
                                 {"arguments", step.action.arguments},
                                 {"joint", "j" + std::to_string(step.rotation.joint)},
                                 {"direction", step.rotation.direction},
                                 {"angle_deg", step.rotation.angle_deg},
                                 {"holding",
                                  {{"arm", step.holding.arm},
                                   {"link", link_json(step.holding.link)},
                                   {"holds", step.holding.holds},
                                   {"along", step.holding.along},
                                   {"pose", pose_json(step.holding.pose)},
                                   {"joints", joints_json(names_of(step.holding.arm), step.holding.q)}}},
                                 {"rotating",
                                  {{"arm", step.rotating.arm},
                                   {"link", link_json(step.rotating.link)},
                                   {"along", step.rotating.along},
                                   {"waypoints", waypoints}}},
                                 {"joint_motion_rad", step.joint_motion}});
  }
  document["feasible"] = result.feasible();
  document["infeasible"] = json::array();
  for (const InfeasibleStep& step : result.infeasible) {
    json failures = json::array();
    for (const ArmFailure& failure : step.failures) failures.push_back(failure_json(failure));
    document["infeasible"].push_back({{"step", step.index},
                                      {"action", step.action.action},
                                      {"arguments", step.action.arguments},
                                      {"joint", "j" + std::to_string(step.rotation.joint)},
                                      {"direction", step.rotation.direction},
                                      {"angle_deg", step.rotation.angle_deg},
                                      {"reason", step.reason},
                                      {"failures", failures}});
  }
  return document.dump(2) + "\n";
}

}  // namespace artiplan::robot
