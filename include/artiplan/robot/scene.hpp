#pragma once
// The scene of a manipulation: where the table (and so the object) is in the robot's base frame, how the
// grippers approach the links, and which two arms of the robot do the work. Read from a JSON file
// (schema in docs/robot.md); every field has a default matching Baxter at the simulated cafe table.

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "artiplan/articulated/object.hpp"

namespace artiplan::robot {

/// A scene file that cannot be used; the message names the file and the field.
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A planar frame lying on a horizontal surface: origin (metres) and heading (degrees) in the robot base frame.
struct TableFrame {
  double x = 0.65;  ///< the object's table frame sits 0.65 m in front of `base` ...
  double y = 0.0;
  double z = -0.155;  ///< ... on the table top, 0.155 m below `base` (Gazebo cafe table: 0.775 − 0.93)
  double yaw_deg = 0.0;
  /// The table top's extent in this frame (metres) and its thickness, for the collision model. The default is a
  /// generous table in front of the robot.
  double min_x = -0.45, max_x = 0.95, min_y = -1.2, max_y = 1.2;
  double thickness = 0.04;
};

/// The object's links as boxes for the collision model and the grasp check: each link is a bar of its length, this
/// width and this height, lying on the table top.
struct LinkShape {
  double width = 0.04;   ///< m, across the link (what the gripper's jaws close on)
  double height = 0.02;  ///< m, above the table top
};

struct GraspSettings {
  double height = 0.015;          ///< gripper endpoint above the table top when grasping (m)
  double approach_height = 0.10;  ///< pre-grasp and retreat: this far above the grasp (m)
  double arc_step_deg = 5.0;      ///< largest rotation between two arc waypoints
  double max_joint_step = 0.5;    ///< rad: a larger change of any joint between consecutive waypoints of a
                                  ///< grasped motion is a discontinuity (the arm would have to reconfigure)
  /// Two grippers closer than this (grasp point to grasp point, m) collide: Baxter's wrists are cylinders of
  /// radius 0.06 m above top-down grippers, plus 1 cm. A rotation whose grasps come closer than this on their
  /// midpoints is grasped off the midpoints, away from the shared joint; if that is not enough, it is refused.
  double min_separation = 0.13;
  /// The closest a grasp point may come to either end of its link (m): half a fingertip along the link plus 5 mm.
  double end_margin = 0.026;
};

/// One arm: the chain from `base_link` to the gripper endpoint `tip_link`, and its configuration before the
/// first step (joint name → value; joints not listed start at 0, clamped into their limits).
struct ArmSpec {
  std::string name;
  std::string base_link;
  std::string tip_link;
  std::vector<std::pair<std::string, double>> start;
  /// Where the arm waits out of the other arm's way (joint name → value, as `start`; empty: the start pose): while
  /// the other arm turns j1 alone, and before the other arm moves to a hold that its current pose is in the way of.
  std::vector<std::pair<std::string, double>> park;
  /// The gap between the finger pads with the gripper closed and open (m): a link narrower than `jaw_closed` cannot
  /// be gripped, one wider than `jaw_open` less 2 mm of play does not fit between the fingers.
  double jaw_closed = 0.0;
  double jaw_open = 1.0;
};

struct Scene {
  TableFrame table;
  /// The object's base pose in the table frame; when absent, the object description's own base pose is used.
  std::optional<articulated::Pose2> object_base;
  GraspSettings grasp;
  LinkShape links;
  std::vector<ArmSpec> arms = baxter_arms();

  /// Baxter's arms from `base` to `left_gripper` / `right_gripper`, starting at the untuck pose of tuck_arms.py,
  /// parking at the neutral pose of baxter_interface (grippers 0.84 m out to the sides, 0.22 m above the table), with
  /// the electric gripper's extended_narrow fingers in slot 2: paddle tips on the left (pads 16 mm apart closed, 57.7
  /// mm open), half-round tips on the right (6.5 mm, 48.2 mm).
  static std::vector<ArmSpec> baxter_arms();
};

/// Parses scene JSON; missing fields keep their defaults, unknown fields and wrong types are errors.
/// Throws SceneError("SOURCE: field: what is wrong").
Scene parse_scene(const std::string& json_text, const std::string& source_name);
Scene load_scene(const std::string& path);
/// The scene as JSON (every field written out).
std::string write_scene(const Scene& scene);

}  // namespace artiplan::robot
