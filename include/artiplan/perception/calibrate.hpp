#pragma once
// Calibrating a camera from images of tags: its intrinsics and lens distortion from a handful of views of a tag
// board (OpenCV's calibrateCamera), and its pose on the table from the reference tags (and any other tag lying on
// the table) in one or more images.

#include <map>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "artiplan/perception/board.hpp"
#include "artiplan/perception/camera.hpp"
#include "artiplan/perception/table_frame.hpp"
#include "artiplan/perception/tag_detector.hpp"

namespace artiplan::perception {

/// Which lens coefficients are estimated (the others stay 0). Few views estimate few coefficients well.
enum class DistortionModel {
  none,      ///< pinhole
  radial,    ///< k1, k2
  standard,  ///< k1, k2, p1, p2
  full,      ///< k1, k2, p1, p2, k3
};
/// "none", "radial", "standard", "full"; throws std::invalid_argument for anything else.
DistortionModel parse_distortion_model(const std::string& name);

struct IntrinsicsOptions {
  DistortionModel distortion = DistortionModel::standard;
  std::size_t min_tags_per_image = 4;  ///< an image showing fewer board tags is left out
  std::size_t min_images = 3;
  DetectorOptions detector;
  std::string camera_name = "calibrated";
};

struct IntrinsicsCalibration {
  /// Intrinsics and distortion; the pose is left to the reference tags (`pose_from_reference_tag`).
  CameraDescription camera;
  double rms_px = 0;                   ///< RMS reprojection error over every corner used
  std::vector<std::size_t> tags_used;  ///< per image: board tags found (0: image left out)
  std::vector<double> image_rms_px;    ///< per image (0 when left out)
};

/// Calibrates from `images` (all of one size) of `board`, each showing the board from a different angle. Throws
/// std::invalid_argument when the images differ in size, PerceptionError(tag_missing) when fewer than `min_images`
/// images show enough board tags.
IntrinsicsCalibration calibrate_intrinsics(const std::vector<cv::Mat>& images, const TagBoard& board,
                                           const IntrinsicsOptions& options = {});

struct PoseCalibration {
  CameraDescription camera;  ///< the input camera with `pose` set and `pose_from_reference_tag` cleared
  FusedTableFrame frame;     ///< per image frames and their spread
};

/// The camera's pose on the table from `images` of one still camera: `references` fix the table frame,
/// `plane_tags` (id → size) are other tags lying on the table (an object's link tags). Throws PerceptionError as
/// estimate_table_frame (image_unreadable for an image not of the camera's size).
PoseCalibration calibrate_pose(const std::vector<cv::Mat>& images, const CameraDescription& camera,
                               const std::string& tag_family, const std::vector<PlacedTag>& references,
                               const std::map<int, double>& plane_tags, const DetectorOptions& detector = {},
                               const TableFrameOptions& options = {});

}  // namespace artiplan::perception
