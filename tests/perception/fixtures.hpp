#pragma once
// Shared fixtures of the perception tests: the bundled object and camera files, and small rendered scenes.

#include <opencv2/calib3d.hpp>
#include <string>
#include <vector>

#include "artiplan/articulated/object_file.hpp"
#include "artiplan/perception/camera.hpp"
#include "artiplan/perception/render.hpp"

namespace artiplan::perception::testing {

inline std::string data_path(const std::string& name) {
  return std::string(ARTIPLAN_TEST_DATA_DIR) + "/perception/" + name;
}

/// Three 20 cm links with 5 cm tags seen by a 320×240 camera 0.7 m above the table.
inline articulated::ObjectDescription three_links() {
  return articulated::load_object_description(data_path("three_links.json"));
}
inline CameraDescription small_camera() {
  return load_camera_description(data_path("camera_small.json"));
}

inline RenderOptions quick_render(double noise = 2.0, std::uint64_t seed = 7) {
  RenderOptions options;
  options.noise_sigma = noise;
  options.seed = seed;
  options.supersampling = 2;
  return options;
}

// Where the lens puts a table point, by OpenCV's forward model (independent of the library's own projection).
inline cv::Point2d projected(const CameraDescription& camera, const cv::Point3d& table_point) {
  const cv::Vec3d p = camera.pose->to_camera({table_point.x, table_point.y, table_point.z});
  std::vector<cv::Point2d> out;
  std::vector<double> coefficients(camera.distortion.begin(), camera.distortion.end());
  cv::projectPoints(std::vector<cv::Point3d>{{p[0], p[1], p[2]}}, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0),
                    cv::Mat(camera.camera_matrix()), coefficients, out);
  return out[0];
}

}  // namespace artiplan::perception::testing
