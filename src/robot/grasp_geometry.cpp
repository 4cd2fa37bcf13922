// Poses of grippers and links in the robot base frame.
#include <cmath>
#include <numbers>

#include "artiplan/robot/targets.hpp"

namespace artiplan::robot {

namespace {
constexpr double radians_per_degree = std::numbers::pi / 180.0;

/// An angle in degrees wrapped into (-180, 180].
double wrap_degrees(double degrees) {
  double wrapped = std::fmod(degrees, 360.0);
  if (wrapped <= -180.0) wrapped += 360.0;
  if (wrapped > 180.0) wrapped -= 360.0;
  return wrapped;
}
}  // namespace

GripperPose gripper_pose(const KinematicChain& chain, const Eigen::VectorXd& q) {
  const Eigen::Isometry3d pose = forward_kinematics(chain, q);
  GripperPose result;
  result.position = pose.translation();
  // The jaw's long side is the tool x axis; its heading in the table plane is the grasp yaw.
  result.yaw_deg = wrap_degrees(std::atan2(pose.linear()(1, 0), pose.linear()(0, 0)) / radians_per_degree);
  result.orientation = Eigen::Quaterniond(pose.linear()).normalized();
  return result;
}

Eigen::Isometry3d top_down_pose(const Eigen::Vector3d& position, double yaw_deg) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  // Rx(π) turns the tool z axis to point down (and y with it); Rz(yaw) then turns the jaw about the vertical.
  pose.linear() = (Eigen::AngleAxisd(yaw_deg * radians_per_degree, Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()))
                      .toRotationMatrix();
  pose.translation() = position;
  return pose;
}

LinkGrasp link_grasp(const Scene& scene, const articulated::ArticulatedObject& object,
                     const std::vector<double>& absolute, std::size_t link) {
  articulated::ArticulatedObject placed = object;
  if (scene.object_base) placed.base = *scene.object_base;
  const std::vector<articulated::Point2> points = articulated::chain_points(placed, absolute);
  const articulated::Point2 from = points.at(link - 1);
  const articulated::Point2 to = points.at(link);
  const double mid_x = (from.x + to.x) / 2, mid_y = (from.y + to.y) / 2;
  const double yaw = scene.table.yaw_deg * radians_per_degree;
  const Eigen::Vector3d position(scene.table.x + std::cos(yaw) * mid_x - std::sin(yaw) * mid_y,
                                 scene.table.y + std::sin(yaw) * mid_x + std::cos(yaw) * mid_y,
                                 scene.table.z + scene.grasp.height);
  return {position, scene.table.yaw_deg + placed.base.theta_deg + absolute.at(link - 1)};
}

const char* to_string(WaypointKind kind) {
  switch (kind) {
    case WaypointKind::pre_grasp: return "pre_grasp";
    case WaypointKind::grasp: return "grasp";
    case WaypointKind::arc: return "arc";
    case WaypointKind::release: return "release";
    case WaypointKind::retreat: return "retreat";
  }
  return "?";
}

const char* to_string(FailureReason reason) {
  switch (reason) {
    case FailureReason::out_of_reach: return "out of reach";
    case FailureReason::joint_limits: return "joint limits";
    case FailureReason::discontinuity: return "discontinuity";
  }
  return "?";
}

}  // namespace artiplan::robot
