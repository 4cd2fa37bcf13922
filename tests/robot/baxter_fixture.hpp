#pragma once
// The shipped Baxter URDF and the named arm configurations of the fact sheet, shared by the robot tests.
#include <Eigen/Core>
#include <string>

#include "artiplan/robot/urdf.hpp"

namespace artiplan::robot::testing {

inline std::string baxter_urdf_path() { return std::string(ARTIPLAN_SOURCE_DIR) + "/robots/baxter.urdf"; }

inline const RobotModel& baxter() {
  static const RobotModel model = RobotModel::from_file(baxter_urdf_path());
  return model;
}

inline Eigen::VectorXd joints(std::initializer_list<double> values) {
  Eigen::VectorXd q(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double v : values) q[i++] = v;
  return q;
}

// Order s0, s1, e0, e1, w0, w1, w2 (baxter_interface / tuck_arms.py).
inline Eigen::VectorXd neutral() { return joints({0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0}); }
inline Eigen::VectorXd untuck_left() { return joints({-0.08, -1.0, -1.19, 1.94, 0.67, 1.03, -0.50}); }
inline Eigen::VectorXd untuck_right() { return joints({0.08, -1.0, 1.19, 1.94, -0.67, 1.03, 0.50}); }

}  // namespace artiplan::robot::testing
