#pragma once
// Where a detected tag is: its 3-D pose from its own corners (for the out-of-plane checks and the reference tag),
// and its pose on the table plane from back-projecting its corners (for the link orientations).

#include <array>
#include <opencv2/core.hpp>
#include <vector>

#include "artiplan/articulated/object.hpp"
#include "artiplan/perception/board.hpp"
#include "artiplan/perception/camera.hpp"
#include "artiplan/perception/tag_detector.hpp"

namespace artiplan::perception {

/// Corners with the lens distortion removed, in pixels of the ideal pinhole camera (same order as detected).
std::array<cv::Point2d, 4> undistorted_corners(const TagDetection& detection, const CameraDescription& camera);

/// The tag's pose in the camera frame, in the tag frame used by AprilTag (origin at the centre, x to the right
/// and y down of the tag as drawn, z into the tag): X_camera = rotation * X_tag + translation.
struct TagPose3 {
  cv::Matx33d rotation = cv::Matx33d::eye();
  cv::Vec3d translation{0, 0, 0};
  double reprojection_px = 0;  ///< RMS distance between detected and re-projected corners
};

/// Pose from the tag's four corners alone (a homography decomposition refined by Levenberg–Marquardt on the
/// reprojection error). `tag_size_m` is the edge of the black square.
TagPose3 estimate_tag_pose3(const TagDetection& detection, const CameraDescription& camera, double tag_size_m);

/// Both solutions of the tag's planar pose ambiguity (IPPE on the four corners, OpenCV's SOLVEPNP_IPPE_SQUARE), the
/// one of smaller reprojection error first; one solution when the other is behind the camera, none for degenerate
/// corners. A small tag seen obliquely often fits its corners about equally well in both: only other evidence (the
/// table plane) tells them apart.
std::vector<TagPose3> tag_pose_solutions(const TagDetection& detection, const CameraDescription& camera,
                                         double tag_size_m);

/// The table's upward normal in the camera frame if the tag lies flat on the table in this pose.
cv::Vec3d table_normal_in_camera(const TagPose3& pose);

/// The camera's pose on the table from a tag at a known place on it seen in the pose `seen`.
CameraPose camera_pose_from_placed_tag(const TagPose3& seen, const PlacedTag& placed);

/// A placed tag's corners in the table frame, in the detector's order (bottom-left, bottom-right, top-right,
/// top-left of the tag as drawn).
std::array<cv::Point3d, 4> placed_tag_corners(const PlacedTag& tag);

/// The table frame as seen from a reference tag lying on the table: its centre is the origin, its drawn x axis is
/// the table's x axis and its drawn "up" is the table's y axis (z up out of the table).
CameraPose camera_pose_from_reference_tag(const TagPose3& reference);

/// The tag on the table plane, from its corners back-projected along their rays onto z = 0.
struct TablePlaneTag {
  articulated::Pose2 pose;     ///< centre (metres) and heading of the tag's drawn x axis (degrees, CCW from x)
  double edge_m = 0;           ///< mean edge length of the back-projected square (metres)
  double reprojection_px = 0;  ///< RMS of detected corners against the ideal square of the given size on the plane
  /// Out-of-plane tilt implied by the foreshortening of the back-projected square (its affine fit's singular
  /// values: cos(tilt) = smaller / larger). A single small tag's own 3-D pose is too ambiguous for this.
  double tilt_deg = 0;
  /// Height above the table implied by the back-projected square's scale against the nominal size.
  double height_m = 0;
};

/// Throws std::invalid_argument when a corner's ray misses the table (a camera looking away from it).
TablePlaneTag locate_on_table(const TagDetection& detection, const CameraDescription& camera, const CameraPose& pose,
                              double tag_size_m);

}  // namespace artiplan::perception
