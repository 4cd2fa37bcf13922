#pragma once
// The collision model of a two-armed robot at the table: each arm's links and its gripper (fingers open or
// closed) as primitive shapes, the robot's body (torso, pedestal, head), the table top, and the object's links as
// boxes. Checked with FCL (inside the module) for the pairs arm–arm, arm–body, arm–table, arm–object and, within
// one arm, the non-adjacent pairs the geometry enables (self-collision); the
// fingers of a gripper closed on a link are exempt against that link only. The geometry is read from a JSON file
// (robots/baxter_collision.json; schema in docs/robot.md).

#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "artiplan/articulated/object.hpp"
#include "artiplan/robot/scene.hpp"
#include "artiplan/robot/targets.hpp"

namespace artiplan::robot {

/// A primitive in its frame: box (size x, y, z), cylinder (radius, length; axis = local z) or sphere (radius).
struct CollisionShape {
  enum class Kind { box, cylinder, sphere };
  std::string name;
  Kind kind = Kind::box;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< box: x y z; cylinder: radius, length, 0; sphere: radius, 0, 0
  /// Arm shapes: the frame they move with — a joint suffix ("s0" is the frame of the link after joint <arm>_s0),
  /// "tip", or a frame of `tip_frames`. Body shapes: the robot base frame (empty).
  std::string frame;
  Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();  ///< the shape's centre and axes in its frame
  int finger = 0;    ///< +1 / -1: moves with the l / r finger (along ±y by the finger travel when open); 0: rigid
  bool body = true;  ///< checked against the robot's body (the SRDF's enabled arm–torso pairs)
  /// The radius of a sphere about the shape's centre that holds it.
  [[nodiscard]] double bounding_radius() const;
};

struct CollisionGeometry {
  std::string robot;
  std::map<std::string, Eigen::Isometry3d> tip_frames;            ///< name → pose in the tip (gripper endpoint) frame
  double finger_travel = 0;                                       ///< m each finger moves out from closed to open
  std::vector<CollisionShape> arm;                                ///< the same for every arm
  std::map<std::string, std::vector<CollisionShape>> fingertips;  ///< per arm name, added to `arm`
  /// Pairs (shape of the first arm, shape of the second) never checked: neighbours at the shoulders.
  std::vector<std::pair<std::string, std::string>> arm_arm_disabled;
  /// Pairs of shapes of one arm checked against each other (the SRDF's enabled self-collision pairs: links that are
  /// not neighbours); every other pair within an arm is not checked.
  std::vector<std::pair<std::string, std::string>> self_enabled;
  std::vector<CollisionShape> body;  ///< in the robot's base frame
};

/// Parses the geometry JSON; throws RobotModelError("SOURCE: field: what is wrong").
CollisionGeometry parse_collision_geometry(const std::string& json_text, const std::string& source_name);
CollisionGeometry load_collision_geometry(const std::string& path);

/// One arm at one instant: its joints, its gripper, and the link (1-based, 0 for none) its fingers are closed on.
struct ArmState {
  Eigen::VectorXd q;
  bool closed = false;
  std::size_t grasped_link = 0;
};

/// Everything that moves: both arms and the object's absolute orientations (degrees, l1..ln; any real values, so
/// a rotation can be interpolated without wrapping).
struct WorldState {
  std::vector<ArmState> arms;
  std::vector<double> absolute_deg;
};

/// The first colliding pair found: names like "left.wrist", "right.l_finger_tip", "body.torso", "table", "l3".
struct Contact {
  std::string first;
  std::string second;
  [[nodiscard]] std::string describe() const { return first + " touches " + second; }
};

/// The placed shapes of one arm at one configuration (for drawing footprints and for tests).
struct PlacedShape {
  const CollisionShape* shape = nullptr;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< in the robot base frame
};

struct CollisionOptions {
  /// A segment is checked at samples close enough that no point of an arm or of the object moves more than this
  /// between two consecutive samples (m).
  double max_sample_motion = 0.01;
  /// Shapes of the arms are inflated by this (m) in every check: a safety margin.
  double padding = 0.0;
};

/// The collision model of one scene. Not thread-safe: checks reuse the FCL objects.
class CollisionChecker {
 public:
  CollisionChecker(const CollisionGeometry& geometry, const std::vector<Arm>& arms, const Scene& scene,
                   const articulated::ArticulatedObject& object, CollisionOptions options = {});
  ~CollisionChecker();
  CollisionChecker(CollisionChecker&&) noexcept;
  CollisionChecker& operator=(CollisionChecker&&) noexcept;

  /// The first colliding pair at this instant, or nothing.
  [[nodiscard]] std::optional<Contact> check(const WorldState& state) const;
  /// The first colliding pair along the straight interpolation (joints and object angles) from `from` to `to`
  /// (gripper states and grasps taken from `from`), both ends included; `fraction` receives where it was found.
  [[nodiscard]] std::optional<Contact> check_motion(const WorldState& from, const WorldState& to,
                                                    double* fraction = nullptr) const;
  /// How many samples check_motion takes for this motion (≥ 2).
  [[nodiscard]] std::size_t samples_for(const WorldState& from, const WorldState& to) const;

  /// Where an arm's shapes are at q (fingers open or closed).
  [[nodiscard]] std::vector<PlacedShape> place_arm(std::size_t arm, const Eigen::VectorXd& q, bool closed) const;
  [[nodiscard]] std::size_t num_arms() const;
  [[nodiscard]] const Arm& arm(std::size_t index) const;
  /// States checked so far (each sample of a motion counts once).
  [[nodiscard]] std::uint64_t checks() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace artiplan::robot
