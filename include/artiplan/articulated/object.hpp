#pragma once
// An articulated object on the table: a chain of links l1..ln joined by revolute joints j1..jn, joint j_i
// between l_{i-1} and l_i. l0 is the paper's hidden link: the fixed reference frame on the table, so j1 is
// the joint that fixes the chain's first link to that frame (Capitanelli et al. 2017, Sec. 4.1, Fig. 4).

#include <cstddef>
#include <vector>

namespace artiplan::articulated {

struct Point2 {
  double x = 0;
  double y = 0;
};

/// A pose on the table plane: position in metres, heading in degrees (counter-clockwise from the table's x axis).
struct Pose2 {
  double x = 0;
  double y = 0;
  double theta_deg = 0;
};

struct ArticulatedObject {
  std::vector<double> link_lengths;  ///< metres, l1..ln
  Pose2 base;                        ///< pose of j1 on the table; theta_deg is the orientation of the hidden link l0
  [[nodiscard]] std::size_t num_links() const { return link_lengths.size(); }
};

/// Orientations in degrees. `absolute[i]` is the orientation of link l_{i+1} relative to the hidden link l0
/// (the object's frame on the table); `relative[i]` is the angle of joint j_{i+1}: orientation of l_{i+1}
/// minus that of l_i (with l0 for j1). Both normalised to [0, 360).
std::vector<double> to_relative(const std::vector<double>& absolute);
std::vector<double> to_absolute(const std::vector<double>& relative);

/// Normalises an angle in degrees to [0, 360).
double normalize_degrees(double degrees);

/// Planar forward kinematics: the positions of j1..jn followed by the free end of ln (n+1 points), in the table
/// frame, from the object's base pose and absolute orientations.
std::vector<Point2> chain_points(const ArticulatedObject& object, const std::vector<double>& absolute);

/// One physical manipulation step: joint j_`joint` (1-based) turns by `direction`·`angle_deg` (direction +1
/// counter-clockwise, -1 clockwise): the links downstream of the joint (l_joint..ln) rotate about it while the
/// upstream part (l0..l_{joint-1}) is held still. So absolute orientations of l_joint..ln all change by the step,
/// the relative angle of j_joint alone changes.
struct Rotation {
  std::size_t joint = 1;
  int direction = +1;
  double angle_deg = 0;
};

/// The absolute orientations after a rotation.
std::vector<double> apply_rotation(const std::vector<double>& absolute, const Rotation& rotation);

}  // namespace artiplan::articulated
