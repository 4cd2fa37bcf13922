#pragma once
// AprilTag detection (the AprilTag C library) on a grayscale image, and the tags' own images for the renderer.

#include <array>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace artiplan::perception {

/// The supported tag families, by their AprilTag names.
const std::vector<std::string>& supported_tag_families();

/// Geometry of a family's tags, in cells.
struct TagFamilyInfo {
  std::string name;
  int total_width = 0;      ///< cells across the whole tag image
  int width_at_border = 0;  ///< cells across the detected black square (the "tag size")
  int code_count = 0;       ///< number of ids
};
/// Throws std::invalid_argument naming the family when it is not supported.
TagFamilyInfo tag_family_info(const std::string& family);

/// The tag's image, one pixel per cell (0 black, 255 white), total_width × total_width; throws
/// std::invalid_argument for an unknown family or an id out of range.
cv::Mat tag_image(const std::string& family, int id);

struct TagDetection {
  int id = -1;
  int hamming = 0;             ///< bits corrected
  double decision_margin = 0;  ///< the detector's confidence (grey levels)
  /// Corners in OpenCV pixel coordinates (pixel centres on whole numbers): bottom-left, bottom-right, top-right,
  /// top-left of the tag as drawn, i.e. the tag frame's (-s/2,+s/2), (+s/2,+s/2), (+s/2,-s/2), (-s/2,-s/2).
  std::array<cv::Point2d, 4> corners;
  cv::Point2d centre;
};

struct DetectorOptions {
  double quad_decimate = 1.0;  ///< 1 keeps small tags (under ~20 px) that decimation loses
  double quad_sigma = 0.0;     ///< Gaussian blur before segmentation; ~0.8 helps on noisy images
  bool refine_edges = true;
  int threads = 1;
};

/// One AprilTag detector for one family. Not thread-safe: use one per thread.
class TagDetector {
 public:
  explicit TagDetector(const std::string& family = "tag36h11", const DetectorOptions& options = {});
  ~TagDetector();
  TagDetector(const TagDetector&) = delete;
  TagDetector& operator=(const TagDetector&) = delete;

  /// Detections in a CV_8UC1 or CV_8UC3 (BGR) image, sorted by id then by x.
  [[nodiscard]] std::vector<TagDetection> detect(const cv::Mat& image) const;
  [[nodiscard]] const std::string& family() const { return family_; }

 private:
  struct Impl;
  std::string family_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace artiplan::perception
