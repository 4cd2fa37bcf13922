#pragma once
// The camera's pose on the table from every tag that lies on it: the reference tags (at known places) fix the
// frame, and every tag, link tags included, constrains the table plane. Each tag's planar pose ambiguity is
// resolved by the hypothesis under which the tags are coplanar; the pose is then fitted jointly to all their
// corners. When the evidence does not decide, or disagrees, a PerceptionError says so: nothing is guessed.

#include <map>
#include <vector>

#include "artiplan/perception/board.hpp"
#include "artiplan/perception/camera.hpp"
#include "artiplan/perception/tag_detector.hpp"

namespace artiplan::perception {

struct TableFrameOptions {
  /// A tag pose whose normal is within this of the table's counts as lying on the table.
  double coplanar_deg = 12;
  /// A tag's second pose solution is a real alternative when its reprojection error is at most this many times the
  /// first's (plus `alternative_slack_px`); otherwise the tag decides its own pose.
  double alternative_ratio = 3.0;
  double alternative_slack_px = 0.5;
  /// After the joint fit a tag's corners may be this far (RMS, pixels) from where the fit puts them; a reference tag
  /// beyond it was moved or is not flat (table_frame_inconsistent), another tag is left out of the fit.
  double max_fit_px = 2.0;
};

struct TableFrame {
  CameraPose pose;                 ///< table → camera
  double rms_px = 0;               ///< RMS corner residual of the joint fit
  std::vector<int> reference_ids;  ///< the reference tags used
  std::vector<int> plane_ids;      ///< the other tags that supported the plane
  std::vector<int> rejected_ids;   ///< tags left out: not coplanar with the rest
  /// Angle between the chosen table normal and the best rejected hypothesis (0 when there was none): how much the
  /// ambiguity mattered.
  double alternative_deg = 0;
};

/// The reference tags of a camera for an object: the camera's `reference_tags` if any, else the object's
/// reference tag at the origin; sizes of 0 resolved to `reference_tag_size_m`, then `object_tag_size_m`.
std::vector<PlacedTag> reference_layout(const CameraDescription& camera, int object_reference_id,
                                        double object_tag_size_m);

/// Estimates the table frame from `detections` (undistorted with the camera's coefficients): `references` are the
/// tags at known places, `plane_tags` (id → size) the other tags known to lie on the table somewhere. Ids seen twice
/// are left out (a reference tag seen twice is a duplicate_tag error). Throws PerceptionError:
/// reference_tag_missing (no reference tag seen), table_frame_ambiguous, table_frame_inconsistent.
TableFrame estimate_table_frame(const std::vector<TagDetection>& detections, const std::vector<PlacedTag>& references,
                                const std::map<int, double>& plane_tags, const CameraDescription& camera,
                                const TableFrameOptions& options = {});

/// The camera pose from several images of the same, fixed camera: the table frame of each (as above), then their
/// mean. Throws PerceptionError as estimate_table_frame (naming the image by its index), and
/// table_frame_inconsistent when two images' poses differ by more than `max_spread_deg` or `max_spread_m`.
struct FusedTableFrame {
  CameraPose pose;
  std::vector<TableFrame> frames;
  double spread_deg = 0;  ///< largest rotation of a frame's pose from the mean
  double spread_m = 0;    ///< largest distance of a frame's camera centre from the mean
};
/// The mean of several table frames of one still camera; throws PerceptionError(table_frame_inconsistent) naming
/// the image (1-based) whose pose is beyond the limits from the mean.
FusedTableFrame fuse_table_frames(const std::vector<TableFrame>& frames, double max_spread_deg = 1.0,
                                  double max_spread_m = 0.01);
FusedTableFrame estimate_table_frame(const std::vector<std::vector<TagDetection>>& frames,
                                     const std::vector<PlacedTag>& references, const std::map<int, double>& plane_tags,
                                     const CameraDescription& camera, const TableFrameOptions& options = {},
                                     double max_spread_deg = 1.0, double max_spread_m = 0.01);

}  // namespace artiplan::perception
