// Poses of grippers and links in the robot base frame.
#include <algorithm>
#include <cmath>
#include <limits>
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
                     const std::vector<double>& absolute, std::size_t link, double along) {
  articulated::ArticulatedObject placed = object;
  if (scene.object_base) placed.base = *scene.object_base;
  const std::vector<articulated::Point2> points = articulated::chain_points(placed, absolute);
  const articulated::Point2 from = points.at(link - 1);
  const articulated::Point2 to = points.at(link);
  const double mid_x = from.x + along * (to.x - from.x), mid_y = from.y + along * (to.y - from.y);
  const double yaw = scene.table.yaw_deg * radians_per_degree;
  const Eigen::Vector3d position(scene.table.x + std::cos(yaw) * mid_x - std::sin(yaw) * mid_y,
                                 scene.table.y + std::sin(yaw) * mid_x + std::cos(yaw) * mid_y,
                                 scene.table.z + scene.grasp.height);
  return {position, scene.table.yaw_deg + placed.base.theta_deg + absolute.at(link - 1)};
}

std::optional<GraspSpacing> space_grasps(const Scene& scene, const articulated::ArticulatedObject& object,
                                         const std::vector<double>& before, const articulated::Rotation& rotation,
                                         double* best_closest) {
  const std::size_t i = rotation.joint;  // holder on l_{i-1}, rotator on l_i, both next to j_i
  const double held_length = object.link_lengths.at(i - 2), turned_length = object.link_lengths.at(i - 1);
  const double margin = scene.grasp.end_margin;
  // The least distance between the two grasp points while l_i turns: a from j_i along l_{i-1}, b along l_i.
  const auto closest = [&](double a, double b) {
    double least = std::numeric_limits<double>::infinity();
    const int samples = std::max(2, static_cast<int>(std::ceil(rotation.angle_deg)) + 1);
    for (int k = 0; k < samples; ++k) {
      const double turned = before[i - 1] + rotation.direction * rotation.angle_deg * k / (samples - 1);
      const double between = (turned - before[i - 2] - 180.0) * radians_per_degree;
      least = std::min(least, std::sqrt(std::max(0.0, a * a + b * b - 2 * a * b * std::cos(between))));
    }
    return least;
  };
  double best = 0;
  constexpr int levels = 10;
  for (int level = 0; level <= levels; ++level) {
    const double u = static_cast<double>(level) / levels;
    const double a = held_length / 2 + u * std::max(0.0, held_length / 2 - margin);
    const double b = turned_length / 2 + u * std::max(0.0, turned_length / 2 - margin);
    const double least = closest(a, b);
    best = std::max(best, least);
    if (least >= scene.grasp.min_separation) return GraspSpacing{1 - a / held_length, b / turned_length, least};
  }
  if (best_closest != nullptr) *best_closest = best;
  return std::nullopt;
}

const char* to_string(WaypointKind kind) {
  switch (kind) {
    case WaypointKind::pre_grasp:
      return "pre_grasp";
    case WaypointKind::grasp:
      return "grasp";
    case WaypointKind::arc:
      return "arc";
    case WaypointKind::release:
      return "release";
    case WaypointKind::retreat:
      return "retreat";
  }
  return "?";
}

const char* to_string(FailureReason reason) {
  switch (reason) {
    case FailureReason::out_of_reach:
      return "out of reach";
    case FailureReason::joint_limits:
      return "joint limits";
    case FailureReason::discontinuity:
      return "discontinuity";
    case FailureReason::collision:
      return "collision";
    case FailureReason::too_narrow:
      return "link narrower than the closed jaws";
    case FailureReason::too_wide:
      return "link wider than the open jaws";
  }
  return "?";
}

}  // namespace artiplan::robot
