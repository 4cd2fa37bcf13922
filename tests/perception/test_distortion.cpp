// Lens distortion: the renderer draws through OpenCV's model exactly, the reader undistorts the detected corners,
// and strong distortion (k1 up to ±0.3) reads as accurately as none.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/calib3d.hpp>

#include "artiplan/perception/perceive.hpp"
#include "artiplan/perception/render.hpp"
#include "artiplan/perception/tag_pose.hpp"
#include "fixtures.hpp"

namespace artiplan::perception {
namespace {

CameraDescription distorted_camera(double k1) {
  CameraDescription camera = load_camera_description(testing::data_path("camera_tilted.json"));
  camera.distortion = {k1, -0.3 * k1 * std::abs(k1), 0.0008, -0.0005, 0};
  return camera;
}

class StrongDistortion : public ::testing::TestWithParam<double> {};

TEST_P(StrongDistortion, DetectedCornersAreWhereTheLensPutsThem) {
  CameraDescription camera = distorted_camera(GetParam());
  Scene scene;
  const std::vector<PlacedTag> tags{{1, 0.0, 0.0, 0, 0.05}, {2, -0.38, 0.28, 30, 0.05}, {3, 0.4, -0.25, 0, 0.05}};
  add_placed_tags(scene, tags);
  const auto found = TagDetector("tag36h11").detect(render_scene(scene, camera, testing::quick_render(0)));
  ASSERT_EQ(found.size(), 3u);
  for (const TagDetection& d : found) {
    const auto corners =
        placed_tag_corners(*std::find_if(tags.begin(), tags.end(), [&](auto& t) { return t.id == d.id; }));
    for (int k = 0; k < 4; ++k)
      EXPECT_LT(cv::norm(d.corners[k] - testing::projected(camera, corners[k])), 0.4) << "tag " << d.id;
    // Undistorting the corners gives the ideal pinhole projection.
    const auto ideal = undistorted_corners(d, camera);
    for (int k = 0; k < 4; ++k) {
      const cv::Vec3d p = camera.pose->to_camera({corners[k].x, corners[k].y, 0});
      const cv::Point2d pinhole(camera.fx * p[0] / p[2] + camera.cx, camera.fy * p[1] / p[2] + camera.cy);
      EXPECT_LT(cv::norm(ideal[k] - pinhole), 0.4) << "tag " << d.id;
    }
  }
}

TEST_P(StrongDistortion, ReadsAsAccuratelyAsWithout) {
  auto object = articulated::load_object_description(testing::data_path("seven_links.json"));
  object.reference_tag_id = 0;
  object.object.base = {-0.25, 0.15, 0};
  const std::vector<double> shape{0, 0, 270, 270, 0, 90, 90};
  CameraDescription camera = distorted_camera(GetParam());
  camera.pose = look_at({0.05, -0.45, 0.95}, {0.05, -0.05, 0});
  RenderOptions render = testing::quick_render(3, 9);
  render.blur_sigma_px = 0.5;
  const cv::Mat image = render_scene(make_scene(object, shape), camera, render);
  PerceptionOptions options;
  options.granularity_deg = 30;
  for (bool from_tag : {false, true}) {
    CameraDescription reading = camera;
    reading.pose_from_reference_tag = from_tag;
    const Perception p = perceive(image, object, reading, options);
    for (std::size_t i = 0; i < shape.size(); ++i) {
      EXPECT_LT(std::abs(std::remainder(p.links[i].absolute_deg - shape[i], 360.0)), 1.0) << "link l" << i + 1;
      EXPECT_LT(p.links[i].reprojection_px, 1.0);
    }
    // Ignoring the distortion reads it wrong (so the test exercises it).
    if (!from_tag) {
      CameraDescription pinhole = reading;
      pinhole.distortion = {0, 0, 0, 0, 0};
      double worst = 0;
      try {
        const Perception q = perceive(image, object, pinhole, options);
        for (std::size_t i = 0; i < shape.size(); ++i)
          worst = std::max(worst, std::abs(std::remainder(q.links[i].absolute_deg - shape[i], 360.0)));
      } catch (const PerceptionError&) {
        worst = 90;
      }
      EXPECT_GT(worst, 2.0);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(K1, StrongDistortion, ::testing::Values(-0.3, 0.3));

}  // namespace
}  // namespace artiplan::perception
