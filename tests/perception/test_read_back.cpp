// Rendered scenes of known configurations are read back as those configurations.
#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <string>

#include "artiplan/perception/perceive.hpp"
#include "artiplan/perception/render.hpp"
#include "fixtures.hpp"

namespace artiplan::perception {
namespace {

double angle_error(double a, double b) {
  return std::abs(std::remainder(a - b, 360.0));
}

Perception read(const std::vector<double>& absolute, int granularity, articulated::Model model,
                const RenderOptions& render = testing::quick_render()) {
  const auto object = testing::three_links();
  const auto camera = testing::small_camera();
  const cv::Mat image = render_scene(make_scene(object, absolute), camera, render);
  PerceptionOptions options;
  options.granularity_deg = granularity;
  options.model = model;
  return perceive(image, object, camera, options);
}

struct Case {
  std::vector<double> absolute;
  int granularity;
};
void PrintTo(const Case& c, std::ostream* out) {
  *out << "absolute";
  for (double a : c.absolute) *out << ' ' << a;
  *out << " at " << c.granularity << " degrees";
}

class ReadBack : public ::testing::TestWithParam<Case> {};

TEST_P(ReadBack, BothModelsReadTheRenderedConfiguration) {
  const Case c = GetParam();
  for (articulated::Model model : {articulated::Model::conditional, articulated::Model::basic}) {
    const Perception p = read(c.absolute, c.granularity, model);
    ASSERT_EQ(p.links.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_LT(angle_error(p.links[i].absolute_deg, c.absolute[i]), 1.5) << "link " << i + 1;
      EXPECT_EQ(p.links[i].tag_id, 11 + static_cast<int>(i));
    }
    std::vector<int> expected;
    for (double a : c.absolute)
      expected.push_back(static_cast<int>(std::lround(a / c.granularity)) % (360 / c.granularity));
    EXPECT_EQ(p.configuration_steps, expected) << articulated::to_string(model);
    EXPECT_EQ(p.absolute.steps, expected);
    EXPECT_EQ(p.relative.steps, relative_steps_from_absolute(expected, c.granularity));
    // The chain closes: each joint where the previous link ends.
    for (std::size_t i = 1; i < 3; ++i) EXPECT_LT(p.links[i].joint_gap_m, 0.01) << "joint j" << i + 1;
    EXPECT_LT(p.links[0].joint_gap_m, 0.01);  // j1 at the object's base
  }
}

INSTANTIATE_TEST_SUITE_P(Configurations, ReadBack,
                         ::testing::Values(Case{{0, 90, 180}, 90}, Case{{315, 45, 0}, 45}, Case{{330, 30, 120}, 30},
                                           Case{{0, 0, 90}, 90}),
                         [](const ::testing::TestParamInfo<Case>& info) {  // e.g. "a0_90_180_by90"
                           std::string name = "a";
                           for (double a : info.param.absolute) name += std::to_string(std::lround(a)) + "_";
                           return name + "by" + std::to_string(info.param.granularity);
                         });

TEST(ReadBackConditions, NoiseBlurAndDarkness) {
  RenderOptions render = testing::quick_render(6.0, 11);
  render.blur_sigma_px = 0.8;
  render.brightness = 0.6;
  const Perception p = read({30, 60, 0}, 30, articulated::Model::conditional, render);
  EXPECT_EQ(p.configuration_steps, (std::vector<int>{1, 2, 0}));
}

TEST(ReadBackConditions, TiltedCameraWithDistortion) {
  auto object = testing::three_links();
  auto camera = testing::small_camera();
  camera.distortion = {-0.12, 0.03, 0.001, -0.001, 0};
  camera.pose = with_tilt(*camera.pose, 25);
  const cv::Mat image = render_scene(make_scene(object, {90, 0, 270}), camera, testing::quick_render(2, 3));
  PerceptionOptions options;
  options.granularity_deg = 45;
  const Perception p = perceive(image, object, camera, options);
  EXPECT_EQ(p.configuration_steps, (std::vector<int>{2, 0, 6}));
  for (const LinkReading& l : p.links) EXPECT_LT(l.reprojection_px, 1.0) << "link " << l.link;
}

TEST(ReadBackConditions, PoseFromTheReferenceTag) {
  auto object = testing::three_links();
  object.reference_tag_id = 0;
  object.object.base = {0.0, 0.1, 0};  // j1 next to the reference tag, which defines the table frame
  auto camera = testing::small_camera();
  camera.reference_tag_size_m = 0.08;
  const cv::Mat image = render_scene(make_scene(object, {0, 270, 0}, 0.08), camera, testing::quick_render(2, 5));
  camera.pose_from_reference_tag = true;
  camera.pose.reset();  // perception must not need it
  PerceptionOptions options;
  options.granularity_deg = 90;
  const Perception p = perceive(image, object, camera, options);
  EXPECT_EQ(p.configuration_steps, (std::vector<int>{0, 3, 0}));
  for (std::size_t i = 0; i < 3; ++i) EXPECT_LT(angle_error(p.links[i].absolute_deg, i == 1 ? 270 : 0), 3.0);
}

TEST(ReadBackConditions, BaseOrientationDefinesL0) {
  auto object = testing::three_links();
  object.object.base.theta_deg = 30;  // absolute orientations are relative to the hidden link l0
  const auto camera = testing::small_camera();
  const cv::Mat image = render_scene(make_scene(object, {0, 270, 0}), camera, testing::quick_render());
  PerceptionOptions options;
  options.granularity_deg = 90;
  const Perception p = perceive(image, object, camera, options);
  EXPECT_EQ(p.configuration_steps, (std::vector<int>{0, 3, 0}));
}

TEST(Render, DeterministicForASeed) {
  const auto object = testing::three_links();
  const auto camera = testing::small_camera();
  const Scene scene = make_scene(object, {0, 90, 90});
  const cv::Mat a = render_scene(scene, camera, testing::quick_render(5, 42));
  const cv::Mat b = render_scene(scene, camera, testing::quick_render(5, 42));
  const cv::Mat c = render_scene(scene, camera, testing::quick_render(5, 43));
  EXPECT_EQ(cv::norm(a, b, cv::NORM_L1), 0);
  EXPECT_GT(cv::norm(a, c, cv::NORM_L1), 0);
  EXPECT_EQ(a.cols, 320);
  EXPECT_EQ(a.rows, 240);
  EXPECT_EQ(a.type(), CV_8UC1);
}

TEST(Render, NeedsACameraPose) {
  auto camera = testing::small_camera();
  camera.pose.reset();
  EXPECT_THROW(render_scene(Scene{}, camera), std::invalid_argument);
  EXPECT_THROW(make_scene(testing::three_links(), {0, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace artiplan::perception
