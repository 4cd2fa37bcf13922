#include "artiplan/perception/calibrate.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>

#include "artiplan/perception/corner_refinement.hpp"
#include "artiplan/perception/errors.hpp"
#include "artiplan/perception/tag_pose.hpp"

namespace artiplan::perception {

DistortionModel parse_distortion_model(const std::string& name) {
  if (name == "none") return DistortionModel::none;
  if (name == "radial") return DistortionModel::radial;
  if (name == "standard") return DistortionModel::standard;
  if (name == "full") return DistortionModel::full;
  throw std::invalid_argument("unknown distortion model '" + name + "' (none, radial, standard, full)");
}

IntrinsicsCalibration calibrate_intrinsics(const std::vector<cv::Mat>& images, const TagBoard& board,
                                           const IntrinsicsOptions& options) {
  if (images.empty()) throw std::invalid_argument("no image to calibrate from");
  const cv::Size size = images.front().size();
  for (std::size_t i = 0; i < images.size(); ++i) {
    if (images[i].empty()) throw std::invalid_argument("image " + std::to_string(i + 1) + " is empty");
    if (images[i].size() != size)
      throw std::invalid_argument("image " + std::to_string(i + 1) + " is " + std::to_string(images[i].cols) + "x" +
                                  std::to_string(images[i].rows) + " but image 1 is " + std::to_string(size.width) +
                                  "x" + std::to_string(size.height));
  }
  std::map<int, const PlacedTag*> on_board;
  for (const PlacedTag& tag : board.tags) on_board[tag.id] = &tag;

  IntrinsicsCalibration result;
  std::vector<std::vector<cv::Point3f>> object_points;
  std::vector<std::vector<cv::Point2f>> image_points;
  std::vector<std::size_t> used_images;
  const TagDetector detector(board.tag_family, options.detector);
  for (std::size_t i = 0; i < images.size(); ++i) {
    std::map<int, int> count;
    const std::vector<TagDetection> found = detector.detect(images[i]);
    for (const TagDetection& d : found) ++count[d.id];
    std::vector<cv::Point3f> object;
    std::vector<cv::Point2f> image;
    std::size_t tags = 0;
    for (const TagDetection& d : found) {
      const auto placed = on_board.find(d.id);
      if (placed == on_board.end() || count[d.id] != 1) continue;  // not the board's, or ambiguous
      const auto corners = placed_tag_corners(*placed->second);
      for (int k = 0; k < 4; ++k) {
        object.emplace_back(static_cast<float>(corners[k].x), static_cast<float>(corners[k].y), 0.0f);
        image.emplace_back(static_cast<float>(d.corners[k].x), static_cast<float>(d.corners[k].y));
      }
      ++tags;
    }
    result.tags_used.push_back(tags >= options.min_tags_per_image ? tags : 0);
    result.image_rms_px.push_back(0);
    if (tags < options.min_tags_per_image) continue;
    object_points.push_back(object);
    image_points.push_back(image);
    used_images.push_back(i);
  }
  if (used_images.size() < options.min_images)
    throw PerceptionError(IssueKind::tag_missing, "only " + std::to_string(used_images.size()) + " of " +
                                                      std::to_string(images.size()) + " images show at least " +
                                                      std::to_string(options.min_tags_per_image) +
                                                      " tags of the board; " + std::to_string(options.min_images) +
                                                      " are needed, from different angles");

  int flags = 0;
  switch (options.distortion) {
    case DistortionModel::none:
      flags = cv::CALIB_FIX_K1 | cv::CALIB_FIX_K2 | cv::CALIB_FIX_K3 | cv::CALIB_ZERO_TANGENT_DIST;
      break;
    case DistortionModel::radial:
      flags = cv::CALIB_FIX_K3 | cv::CALIB_ZERO_TANGENT_DIST;
      break;
    case DistortionModel::standard:
      flags = cv::CALIB_FIX_K3;
      break;
    case DistortionModel::full:
      flags = 0;
      break;
  }
  cv::Mat k, d;
  std::vector<cv::Mat> rvecs, tvecs;
  result.rms_px = cv::calibrateCamera(object_points, image_points, size, k, d, rvecs, tvecs, flags,
                                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-12));
  for (std::size_t v = 0; v < used_images.size(); ++v) {
    std::vector<cv::Point2f> projected;
    cv::projectPoints(object_points[v], rvecs[v], tvecs[v], k, d, projected);
    result.image_rms_px[used_images[v]] =
        cv::norm(projected, image_points[v], cv::NORM_L2) / std::sqrt(static_cast<double>(projected.size()));
  }
  CameraDescription& camera = result.camera;
  camera.name = options.camera_name;
  camera.width = size.width;
  camera.height = size.height;
  camera.fx = k.at<double>(0, 0);
  camera.fy = k.at<double>(1, 1);
  camera.cx = k.at<double>(0, 2);
  camera.cy = k.at<double>(1, 2);
  for (int i = 0; i < 5 && i < static_cast<int>(d.total()); ++i)
    camera.distortion[static_cast<std::size_t>(i)] = d.at<double>(i);
  camera.pose_from_reference_tag = true;
  return result;
}

PoseCalibration calibrate_pose(const std::vector<cv::Mat>& images, const CameraDescription& camera,
                               const std::string& tag_family, const std::vector<PlacedTag>& references,
                               const std::map<int, double>& plane_tags, const DetectorOptions& detector_options,
                               const TableFrameOptions& options) {
  if (images.empty()) throw std::invalid_argument("no image to calibrate from");
  const TagDetector detector(tag_family, detector_options);
  std::vector<std::vector<TagDetection>> frames;
  for (std::size_t i = 0; i < images.size(); ++i) {
    if (images[i].cols != camera.width || images[i].rows != camera.height)
      throw PerceptionError(IssueKind::image_unreadable,
                            "image " + std::to_string(i + 1) + " is " + std::to_string(images[i].cols) + "x" +
                                std::to_string(images[i].rows) + " pixels but the camera describes " +
                                std::to_string(camera.width) + "x" + std::to_string(camera.height));
    frames.push_back(detector.detect(images[i]));
    refine_tag_corners(images[i], tag_family, camera, frames.back());
  }
  PoseCalibration result;
  result.frame = estimate_table_frame(frames, references, plane_tags, camera, options);
  result.camera = camera;
  result.camera.pose = result.frame.pose;
  result.camera.pose_from_reference_tag = false;
  return result;
}

}  // namespace artiplan::perception
