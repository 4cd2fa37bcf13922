#pragma once
// Loading a robot's kinematic chains from a URDF file (parsed with urdfdom inside the module).

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "artiplan/robot/chain.hpp"

namespace artiplan::robot {

/// A URDF that cannot be used: unreadable file, XML/URDF error, unknown link, no chain, unsupported joint.
/// The message names the file and what is wrong.
class RobotModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A parsed URDF. Cheap to copy (shares the parsed model).
class RobotModel {
 public:
  /// Parses URDF text; `source_name` is used in error messages. Throws RobotModelError.
  static RobotModel from_string(const std::string& urdf_text, const std::string& source_name);
  /// Reads and parses a URDF file. Throws RobotModelError.
  static RobotModel from_file(const std::string& path);

  [[nodiscard]] const std::string& name() const;
  [[nodiscard]] const std::string& source() const;
  [[nodiscard]] std::string root_link() const;
  [[nodiscard]] bool has_link(const std::string& link) const;
  [[nodiscard]] std::vector<std::string> link_names() const;

  /// The serial chain from `base_link` down to `tip_link` (base must be an ancestor of tip). Fixed joints
  /// are folded into the neighbouring transforms; mimic, floating and planar joints are rejected.
  /// Throws RobotModelError naming the link that is missing or why there is no chain.
  [[nodiscard]] KinematicChain chain(const std::string& base_link, const std::string& tip_link) const;

  /// The fixed pose of `link` in `base_link` with every joint in between at zero (for frames such as cameras).
  [[nodiscard]] Eigen::Isometry3d pose_at_zero(const std::string& base_link, const std::string& link) const;

  struct Impl;

 private:
  explicit RobotModel(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
  std::shared_ptr<const Impl> impl_;
};

}  // namespace artiplan::robot
