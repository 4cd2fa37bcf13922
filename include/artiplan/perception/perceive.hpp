#pragma once
// Reading an object's configuration from a camera image: tags → tag poses on the table → per-link orientation,
// position and quality → checks → the configuration discretised to the planning granularity.

#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "artiplan/articulated/encoding.hpp"
#include "artiplan/articulated/object.hpp"
#include "artiplan/articulated/object_file.hpp"
#include "artiplan/perception/camera.hpp"
#include "artiplan/perception/corner_refinement.hpp"
#include "artiplan/perception/errors.hpp"
#include "artiplan/perception/table_frame.hpp"
#include "artiplan/perception/tag_detector.hpp"

namespace artiplan::perception {

struct PerceptionOptions {
  int granularity_deg = 90;  ///< δ: a divisor of 360
  /// The model whose angles are discretised and checked for ambiguity: absolute link orientations (conditional)
  /// or joint angles (basic).
  articulated::Model model = articulated::Model::conditional;
  /// Largest distance from the nearest multiple of δ that still reads as that multiple; beyond it the angle is
  /// ambiguous. A value <= 0 means min(δ/4, 10°).
  double angle_tolerance_deg = 0;
  double max_joint_gap_m = 0.03;      ///< consecutive links' shared joint may be this far apart
  double max_base_offset_m = -1;      ///< j1 may be this far from the object's base pose (< 0: not checked)
  double max_tilt_deg = 25;           ///< a tag's normal may be this far from the table's
  double max_height_m = 0.05;         ///< a tag's centre may be this far above or below the table
  double max_reprojection_px = 3.0;   ///< a warning beyond this
  double min_decision_margin = 20;    ///< a warning below this
  bool unknown_tag_is_error = false;  ///< a stray tag is a warning unless this is set
  /// Links (1-based) an arm holds: a missing tag of one of them is `tag_occluded` (expected: a gripper hides it),
  /// not `tag_missing`.
  std::vector<std::size_t> held_links;
  /// Several frames: a link's readings may be this far from their median (orientation, tag position) before the
  /// link is `unstable_link`.
  double max_frame_spread_deg = 2.0;
  double max_frame_spread_m = 0.01;
  DetectorOptions detector;
  /// Refine each detected tag's corners by fitting its whole pattern to the image (corner_refinement.hpp).
  bool refine_corners = true;

  [[nodiscard]] double tolerance_deg() const;
};

/// What was read for one link.
struct LinkReading {
  std::size_t link = 0;  ///< 1-based
  int tag_id = -1;
  double absolute_deg = 0;               ///< orientation relative to the hidden link l0, [0, 360)
  double relative_deg = 0;               ///< joint angle: this link minus the previous one (l0 for l1), [0, 360)
  articulated::Point2 tag_position;      ///< tag centre on the table (metres, table frame)
  articulated::Point2 joint_upstream;    ///< position of this link's upstream joint implied by the tag
  articulated::Point2 joint_downstream;  ///< position of its downstream joint (or free end)
  double joint_gap_m = 0;                ///< distance from the previous link's downstream joint (from the base for l1)
  double decision_margin = 0;
  double reprojection_px = 0;
  double tilt_deg = 0;
  double height_m = 0;
  std::size_t frames_seen = 1;  ///< frames in which the tag was read (several frames: the median of those)
  double spread_deg = 0;        ///< largest distance of a frame's orientation from the median
};

/// A configuration discretised to δ: per link the nearest multiple (in steps), and how far the angle was from it.
struct Discretised {
  std::vector<int> steps;
  std::vector<double> deviation_deg;  ///< angle minus steps·δ, wrapped to (-180, 180]
};
Discretised discretise(const std::vector<double>& angles_deg, int granularity_deg);

/// Absolute steps from joint steps (cumulative sum modulo 360/δ), and back.
std::vector<int> absolute_steps_from_relative(const std::vector<int>& relative_steps, int granularity_deg);
std::vector<int> relative_steps_from_absolute(const std::vector<int>& absolute_steps, int granularity_deg);

struct Perception {
  std::vector<LinkReading> links;
  CameraPose camera_pose;                 ///< the pose used (given, or from the reference tag)
  std::optional<TableFrame> table_frame;  ///< how the pose was found, when it came from the tags on the table
  std::vector<TagDetection> detections;   ///< of the last image
  std::vector<Issue> issues;              ///< warnings (errors throw)
  int granularity_deg = 90;
  articulated::Model model = articulated::Model::conditional;
  Discretised absolute;  ///< link orientations discretised (what the conditional model reads)
  Discretised relative;  ///< joint angles discretised (what the basic model reads)
  /// The initial configuration for the chosen model, as absolute steps (articulated::ProblemSpec's convention):
  /// `absolute.steps` for conditional, the accumulated `relative.steps` for basic.
  std::vector<int> configuration_steps;
  std::size_t frames = 1;  ///< images fused into this reading

  [[nodiscard]] std::vector<double> absolute_deg() const;
  [[nodiscard]] std::vector<double> relative_deg() const;
};

/// Reads the configuration from detections already made (used by perceive(); exposed for tests and for callers
/// with their own detector). Throws PerceptionError with every finding when any is an error, and
/// std::invalid_argument for inconsistent inputs (a camera without pose, a bad granularity).
Perception read_configuration(const std::vector<TagDetection>& detections, const articulated::ObjectDescription& object,
                              const CameraDescription& camera, const PerceptionOptions& options);

/// Reads the configuration from several frames of the same still scene: per link the median of the frames in which
/// its tag was read (a tag hidden in some frames is read from the others); a link whose readings disagree is an
/// `unstable_link` error, never one of them picked. With the pose from the reference tags, the camera pose is the
/// mean of the frames that show them. Findings of one frame name it ("image 2: ..."). Throws as read_configuration.
Perception read_frames(const std::vector<std::vector<TagDetection>>& frames,
                       const articulated::ObjectDescription& object, const CameraDescription& camera,
                       const PerceptionOptions& options);

/// Detects the object's tags in `image` and reads the configuration. Throws PerceptionError (also for an image of
/// the wrong size) and std::invalid_argument as read_configuration.
Perception perceive(const cv::Mat& image, const articulated::ObjectDescription& object, const CameraDescription& camera,
                    const PerceptionOptions& options);

/// perceive() over several images of the same still scene, fused as read_frames.
Perception perceive_frames(const std::vector<cv::Mat>& images, const articulated::ObjectDescription& object,
                           const CameraDescription& camera, const PerceptionOptions& options);

/// Loads an image file for perceive() (the one place the module decodes image files); throws
/// PerceptionError(image_unreadable) naming the file.
cv::Mat load_image(const std::string& path);

/// A fixed-width text table of the readings, one line per link, for people.
std::string format_link_table(const Perception& perception);

}  // namespace artiplan::perception
