#pragma once
// Times for the joint waypoints of a step: each segment takes as long as its slowest joint needs at the joint's
// velocity limit from the URDF. Kept in one place so that time-parameterised trajectories from the robot module
// can replace it.

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

namespace artiplan::ros {

/// Joint name → velocity limit (rad/s or m/s).
using VelocityLimits = std::map<std::string, double>;

/// The velocity limits of every joint of a URDF that gives one. Throws std::invalid_argument when the text is not a
/// URDF (naming `source_name`).
VelocityLimits velocity_limits_from_urdf(const std::string& urdf_text, const std::string& source_name);

struct TimedWaypoint {
  Eigen::VectorXd q;
  double time_from_start_s = 0;
};

/// `through` timed from `from`: segment i lasts max_j |Δq_j| / v_j (at least `min_segment_s`). Throws
/// std::invalid_argument when a joint has no positive limit or a waypoint's size differs from the joint count.
std::vector<TimedWaypoint> time_waypoints(const std::vector<std::string>& joint_names, const Eigen::VectorXd& from,
                                          const std::vector<Eigen::VectorXd>& through, const VelocityLimits& limits,
                                          double min_segment_s = 0.05);

}  // namespace artiplan::ros
