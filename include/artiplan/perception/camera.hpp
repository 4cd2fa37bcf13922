#pragma once
// The camera looking at the table: pinhole intrinsics, optional lens distortion, and where it is relative to the
// table frame (given, or found from a reference tag fixed on the table: the paper's hidden link l0).

#include <array>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "artiplan/perception/board.hpp"

namespace artiplan::perception {

/// A rigid transform from the table frame (x, y on the table, z up, metres) to the camera frame (OpenCV
/// convention: x right, y down, z along the optical axis): X_camera = rotation * X_table + translation.
struct CameraPose {
  cv::Matx33d rotation = cv::Matx33d::eye();
  cv::Vec3d translation{0, 0, 0};

  [[nodiscard]] cv::Vec3d centre_in_table() const { return -(rotation.t() * translation); }
  [[nodiscard]] cv::Vec3d to_camera(const cv::Vec3d& table_point) const { return rotation * table_point + translation; }
};

/// A camera at `eye` looking at `target` (table frame); `up` is the table direction that appears upwards in the
/// image. Throws std::invalid_argument when eye == target or `up` is parallel to the viewing direction.
CameraPose look_at(const cv::Vec3d& eye, const cv::Vec3d& target, const cv::Vec3d& up = {0, 1, 0});

/// A camera at `position` whose frame has the fixed-axis roll, pitch, yaw (degrees) relative to the table frame:
/// R_table_from_camera = Rz(yaw)·Ry(pitch)·Rx(roll). Roll 180, pitch 0, yaw 0 looks straight down with the table's
/// y axis pointing up in the image.
CameraPose from_roll_pitch_yaw(const cv::Vec3d& position, double roll_deg, double pitch_deg, double yaw_deg);

/// The same camera moved on a sphere about the point its optical axis meets the table, keeping the distance and the
/// azimuth: `tilt_deg` is the angle between the optical axis and the table's downward normal (0 = looking straight
/// down). Used by the renderer and the accuracy tool to tilt a camera.
CameraPose with_tilt(const CameraPose& pose, double tilt_deg);

/// Angle between the optical axis and the table's downward normal, degrees.
double tilt_of(const CameraPose& pose);

struct CameraDescription {
  std::string name;
  int width = 0;   ///< image width, pixels
  int height = 0;  ///< image height, pixels
  double fx = 0, fy = 0, cx = 0, cy = 0;
  std::array<double, 5> distortion{0, 0, 0, 0, 0};  ///< k1, k2, p1, p2, k3 (OpenCV's order)
  /// The camera's pose on the table, when known. With `pose_from_reference_tag` it is only what the renderer uses.
  std::optional<CameraPose> pose;
  /// Find the pose at perception time from the object's reference tag, which defines the table frame.
  bool pose_from_reference_tag = false;
  /// Edge of the reference tag's black square, metres; 0 means the object's tag size.
  double reference_tag_size_m = 0;
  /// The tags fixed on the table that define its frame (four corner tags, a board...), at their places in the
  /// table frame. Empty: the object's reference tag alone, at the origin. A size of 0 means
  /// `reference_tag_size_m`, or the object's tag size.
  std::vector<PlacedTag> reference_tags;

  [[nodiscard]] cv::Matx33d camera_matrix() const { return {fx, 0, cx, 0, fy, cy, 0, 0, 1}; }
  [[nodiscard]] bool has_distortion() const;
};

/// Parses the camera JSON (schema in docs/perception.md); throws std::invalid_argument naming `source_name` and the
/// field that is missing or wrong.
CameraDescription parse_camera_description(const std::string& json_text, const std::string& source_name);
/// Reads and parses a camera file; throws std::invalid_argument (unreadable file or bad content).
CameraDescription load_camera_description(const std::string& path);
/// The JSON text of a camera description (the pose as position + roll/pitch/yaw).
std::string write_camera_description(const CameraDescription& camera);

}  // namespace artiplan::perception
