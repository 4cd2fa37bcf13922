#pragma once
// Synthetic camera images of an object on the table, for tests, demos and the accuracy study: the table, the links
// as bars, and each link's tag drawn from its AprilTag bit pattern, seen through the camera (with its lens
// distortion, inverted exactly), then contrast, brightness, blur and sensor noise. Deterministic for a given seed.

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "artiplan/articulated/object.hpp"
#include "artiplan/articulated/object_file.hpp"
#include "artiplan/perception/board.hpp"
#include "artiplan/perception/camera.hpp"

namespace artiplan::perception {

/// A printed tag lying on the table (or tilted about its own x axis, or raised, to craft bad scenes).
struct SceneTag {
  int id = 0;
  double size_m = 0.04;     ///< edge of the black square
  articulated::Pose2 pose;  ///< centre on the table and heading of the tag's drawn x axis
  double tilt_deg = 0;      ///< rotation about the tag's own x axis (0: flat on the table)
  double height_m = 0;      ///< centre above the table
};

/// A link drawn as a bar from its upstream joint along its heading.
struct SceneBar {
  articulated::Point2 start;
  double heading_deg = 0;
  double length_m = 0;
  double width_m = 0.06;
};

struct Scene {
  std::string tag_family = "tag36h11";
  std::vector<SceneBar> bars;
  std::vector<SceneTag> tags;  ///< drawn above the bars; later tags above earlier ones
};

/// The object at the given absolute orientations (degrees, relative to l0, one per link): a bar and a tag per link,
/// plus the reference tag at the table origin when the object has one (size `reference_tag_size_m`, or the
/// object's tag size when 0).
Scene make_scene(const articulated::ObjectDescription& object, const std::vector<double>& absolute_deg,
                 double reference_tag_size_m = 0);

/// The object as above, with the camera's reference tags (reference_layout: its `reference_tags`, else the object's
/// reference tag at the origin).
Scene make_scene(const articulated::ObjectDescription& object, const std::vector<double>& absolute_deg,
                 const CameraDescription& camera);

/// Adds tags at known places (reference tags, a board) to a scene, the layout moved to `where` on the table.
void add_placed_tags(Scene& scene, const std::vector<PlacedTag>& tags, const articulated::Pose2& where = {0, 0, 0});

/// A calibration board alone on the table, its origin at `where`.
Scene board_scene(const TagBoard& board, const articulated::Pose2& where = {0, 0, 0});

struct RenderOptions {
  double noise_sigma = 0;    ///< Gaussian sensor noise, grey levels
  double blur_sigma_px = 0;  ///< Gaussian blur (defocus), pixels
  double brightness = 1.0;   ///< gain on the whole image
  /// Scales every grey level's distance from mid-grey (128) before the gain: below 1 a flatter, washed-out image.
  double contrast = 1.0;
  double tilt_deg = -1;    ///< >= 0: re-pose the camera at this tilt about the point it looks at (see with_tilt)
  std::uint64_t seed = 1;  ///< noise seed
  int supersampling = 3;   ///< samples per pixel along each axis (anti-aliasing)
  double table_grey = 165, bar_grey = 105, floor_grey = 40;
  double table_half_extent_m = 1.5;  ///< the table is a square of this half size about the table origin
};

/// A CV_8UC1 image of camera.width × camera.height; throws std::invalid_argument when the camera has no pose (a
/// reference-tag-only camera needs a pose to be rendered) or a tag id is not in the family.
cv::Mat render_scene(const Scene& scene, const CameraDescription& camera, const RenderOptions& options = {});

/// Writes the image as PNG; throws std::runtime_error naming the path on failure.
void write_png(const std::string& path, const cv::Mat& image);

}  // namespace artiplan::perception
