#include "artiplan/perception/perceive.hpp"

#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

namespace artiplan::perception {

namespace {

void check_image(const cv::Mat& image, const CameraDescription& camera) {
  if (image.empty()) throw PerceptionError(IssueKind::image_unreadable, "the image is empty");
  if (image.cols != camera.width || image.rows != camera.height)
    throw PerceptionError(IssueKind::image_unreadable, "the image is " + std::to_string(image.cols) + "x" +
                                                           std::to_string(image.rows) + " pixels but the camera '" +
                                                           camera.name + "' describes " + std::to_string(camera.width) +
                                                           "x" + std::to_string(camera.height));
}

}  // namespace

Perception perceive(const cv::Mat& image, const articulated::ObjectDescription& object, const CameraDescription& camera,
                    const PerceptionOptions& options) {
  return perceive_frames({image}, object, camera, options);
}

Perception perceive_frames(const std::vector<cv::Mat>& images, const articulated::ObjectDescription& object,
                           const CameraDescription& camera, const PerceptionOptions& options) {
  if (images.empty()) throw std::invalid_argument("no image to read");
  for (const cv::Mat& image : images) check_image(image, camera);
  const TagDetector detector(object.tag_family, options.detector);
  std::vector<std::vector<TagDetection>> frames;
  for (const cv::Mat& image : images) {
    frames.push_back(detector.detect(image));
    if (options.refine_corners) refine_tag_corners(image, object.tag_family, camera, frames.back());
  }
  return read_frames(frames, object, camera, options);
}

cv::Mat load_image(const std::string& path) {
  if (!std::filesystem::is_regular_file(path))
    throw PerceptionError(IssueKind::image_unreadable, "cannot read image " + path + ": no such file");
  cv::Mat image = cv::imread(path, cv::IMREAD_GRAYSCALE);
  if (image.empty())
    throw PerceptionError(IssueKind::image_unreadable, "cannot read image " + path + ": not a PNG, JPEG or PNM image");
  return image;
}

std::string format_link_table(const Perception& perception) {
  std::ostringstream out;
  char line[256];
  const bool frames = perception.frames > 1;
  std::snprintf(line, sizeof line, "%-5s %5s %8s %8s %5s %5s %8s %8s %7s %7s %7s %6s", "link", "tag", "abs_deg",
                "rel_deg", "abs_k", "rel_k", "x_m", "y_m", "gap_mm", "margin", "rep_px", "tilt");
  out << line << (frames ? "  seen spread\n" : "\n");
  for (std::size_t i = 0; i < perception.links.size(); ++i) {
    const LinkReading& l = perception.links[i];
    const int abs_k = i < perception.absolute.steps.size() ? perception.absolute.steps[i] : -1;
    const int rel_k = i < perception.relative.steps.size() ? perception.relative.steps[i] : -1;
    std::snprintf(line, sizeof line, "l%-4zu %5d %8.2f %8.2f %5d %5d %8.3f %8.3f %7.1f %7.1f %7.2f %6.1f", l.link,
                  l.tag_id, l.absolute_deg, l.relative_deg, abs_k, rel_k, l.tag_position.x, l.tag_position.y,
                  l.joint_gap_m * 1000, l.decision_margin, l.reprojection_px, l.tilt_deg);
    out << line;
    if (frames) {
      std::snprintf(line, sizeof line, " %5zu %6.2f", l.frames_seen, l.spread_deg);
      out << line;
    }
    out << "\n";
  }
  out << "granularity " << perception.granularity_deg << " deg; abs_k, rel_k: orientation and joint angle in steps of "
      << perception.granularity_deg << " deg; model " << articulated::to_string(perception.model);
  if (frames) out << "; median of " << perception.frames << " images (seen: images showing the tag, spread: deg)";
  if (perception.table_frame) {
    std::snprintf(line, sizeof line, "; table frame from %zu reference and %zu link tag(s), fit %.2f px",
                  perception.table_frame->reference_ids.size(), perception.table_frame->plane_ids.size(),
                  perception.table_frame->rms_px);
    out << line;
  }
  out << "\n";
  return out.str();
}

}  // namespace artiplan::perception
