#include "artiplan/ros/trajectory.hpp"

#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace artiplan::ros {

VelocityLimits velocity_limits_from_urdf(const std::string& urdf_text, const std::string& source_name) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(urdf_text);
  if (!model) throw std::invalid_argument(source_name + ": not a readable URDF");
  VelocityLimits limits;
  for (const auto& [name, joint] : model->joints_)
    if (joint && joint->limits && joint->limits->velocity > 0) limits[name] = joint->limits->velocity;
  return limits;
}

std::vector<TimedWaypoint> time_waypoints(const std::vector<std::string>& joint_names, const Eigen::VectorXd& from,
                                          const std::vector<Eigen::VectorXd>& through, const VelocityLimits& limits,
                                          double min_segment_s) {
  std::vector<double> velocity;
  for (const std::string& name : joint_names) {
    const auto found = limits.find(name);
    if (found == limits.end() || !(found->second > 0))
      throw std::invalid_argument("no velocity limit for joint '" + name + "'");
    velocity.push_back(found->second);
  }
  std::vector<TimedWaypoint> timed;
  Eigen::VectorXd previous = from;
  double time = 0;
  for (const Eigen::VectorXd& q : through) {
    if (static_cast<std::size_t>(q.size()) != joint_names.size() ||
        static_cast<std::size_t>(previous.size()) != joint_names.size())
      throw std::invalid_argument("a waypoint has " + std::to_string(q.size()) + " values for " +
                                  std::to_string(joint_names.size()) + " joints");
    double segment = min_segment_s;
    for (std::size_t j = 0; j < joint_names.size(); ++j)
      segment = std::max(
          segment, std::abs(q[static_cast<Eigen::Index>(j)] - previous[static_cast<Eigen::Index>(j)]) / velocity[j]);
    time += segment;
    timed.push_back({q, time});
    previous = q;
  }
  return timed;
}

}  // namespace artiplan::ros
