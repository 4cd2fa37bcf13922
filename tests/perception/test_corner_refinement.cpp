// Corner refinement: fitting each tag's whole pattern brings its corners closer to where the camera (and its lens)
// puts them than the detector's, and leaves a tag it cannot fit as detected.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/calib3d.hpp>

#include "artiplan/perception/corner_refinement.hpp"
#include "artiplan/perception/perceive.hpp"
#include "artiplan/perception/render.hpp"
#include "artiplan/perception/tag_pose.hpp"
#include "fixtures.hpp"

namespace artiplan::perception {
namespace {

// RMS distance of the detections' corners from the true projections of the placed tags.
double corner_error(const std::vector<TagDetection>& found, const std::vector<PlacedTag>& tags,
                    const CameraDescription& camera) {
  double sum = 0;
  for (const TagDetection& d : found) {
    const auto corners =
        placed_tag_corners(*std::find_if(tags.begin(), tags.end(), [&](auto& t) { return t.id == d.id; }));
    for (int k = 0; k < 4; ++k) sum += std::pow(cv::norm(d.corners[k] - testing::projected(camera, corners[k])), 2);
  }
  return std::sqrt(sum / (4.0 * static_cast<double>(found.size())));
}

class Refinement : public ::testing::TestWithParam<double> {};

TEST_P(Refinement, BringsCornersCloserToTheTruth) {
  CameraDescription camera = load_camera_description(testing::data_path("camera_tilted.json"));
  const double k1 = GetParam();
  camera.distortion = {k1, -0.3 * k1 * std::abs(k1), 0.0008, -0.0005, 0};
  const std::vector<PlacedTag> tags{{1, 0.0, 0.0, 7, 0.05},
                                    {2, -0.3, 0.2, 33, 0.05},
                                    {3, 0.3, -0.2, -61, 0.05},
                                    {4, 0.25, 0.22, 118, 0.05},
                                    {5, -0.2, -0.2, 0, 0.04}};
  Scene scene;
  add_placed_tags(scene, tags);
  RenderOptions render = testing::quick_render(4, 11);
  render.blur_sigma_px = 0.8;
  render.brightness = 0.8;
  const cv::Mat image = render_scene(scene, camera, render);
  const std::vector<TagDetection> detected = TagDetector("tag36h11").detect(image);
  ASSERT_EQ(detected.size(), tags.size());
  std::vector<TagDetection> refined = detected;
  const std::vector<CornerFit> fits = refine_tag_corners(image, "tag36h11", camera, refined);
  ASSERT_EQ(fits.size(), tags.size());
  for (const CornerFit& fit : fits) {
    EXPECT_TRUE(fit.refined);
    EXPECT_NEAR(fit.contrast, 0.8 * 255, 25);
    EXPECT_LT(fit.rms_grey, 10);  // sensor noise 4, the rest the model's approximation of the blur
  }
  const double before = corner_error(detected, tags, camera), after = corner_error(refined, tags, camera);
  EXPECT_LT(after, 0.6 * before) << "detector " << before << " px, refined " << after << " px";
  EXPECT_LT(after, 0.1);
}

INSTANTIATE_TEST_SUITE_P(Lens, Refinement, ::testing::Values(0.0, -0.3, 0.3));

// Every family's layout (tagStandard41h12 has code bits outside its black square) is modelled from its own image.
class FamilyRefinement : public ::testing::TestWithParam<const char*> {};

TEST_P(FamilyRefinement, BringsCornersCloserToTheTruth) {
  CameraDescription camera = load_camera_description(testing::data_path("camera_tilted.json"));
  const std::vector<PlacedTag> tags{{1, 0.0, 0.0, 12, 0.05}, {2, -0.25, 0.15, 40, 0.05}, {3, 0.25, -0.15, -70, 0.05}};
  Scene scene;
  scene.tag_family = GetParam();
  add_placed_tags(scene, tags);
  RenderOptions render = testing::quick_render(3, 5);
  render.blur_sigma_px = 0.6;
  const cv::Mat image = render_scene(scene, camera, render);
  const std::vector<TagDetection> detected = TagDetector(GetParam()).detect(image);
  ASSERT_EQ(detected.size(), tags.size());
  std::vector<TagDetection> refined = detected;
  for (const CornerFit& fit : refine_tag_corners(image, GetParam(), camera, refined)) EXPECT_TRUE(fit.refined);
  const double before = corner_error(detected, tags, camera), after = corner_error(refined, tags, camera);
  EXPECT_LT(after, 0.7 * before) << "detector " << before << " px, refined " << after << " px";
}

INSTANTIATE_TEST_SUITE_P(Families, FamilyRefinement, ::testing::Values("tag25h9", "tagStandard41h12"));

TEST(Refinement, KeepsTheDetectorsCornersOfATagAtTheImageBorder) {
  const CameraDescription camera = testing::small_camera();
  Scene scene;
  add_placed_tags(scene, {{1, 0.05, 0.05, 0, 0.05}});
  const cv::Mat image = render_scene(scene, camera, testing::quick_render(2, 3));
  std::vector<TagDetection> found = TagDetector("tag36h11").detect(image);
  ASSERT_EQ(found.size(), 1u);
  // The same detection, shifted so its surround leaves the image.
  for (cv::Point2d& c : found[0].corners) c -= found[0].centre - cv::Point2d(8, 8);
  const std::vector<TagDetection> shifted = found;
  const std::vector<CornerFit> fits = refine_tag_corners(image, "tag36h11", camera, found);
  EXPECT_FALSE(fits[0].refined);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(found[0].corners[k], shifted[0].corners[k]);
}

TEST(Refinement, DoesNotTrustAFitThatWandersFromTheDetection) {
  const CameraDescription camera = testing::small_camera();
  Scene scene;
  add_placed_tags(scene, {{1, 0.05, 0.05, 0, 0.05}});
  const cv::Mat image = render_scene(scene, camera, testing::quick_render(2, 3));
  std::vector<TagDetection> found = TagDetector("tag36h11").detect(image);
  ASSERT_EQ(found.size(), 1u);
  for (cv::Point2d& c : found[0].corners) c += cv::Point2d(2.5, 0);  // the fit moves them back by 2.5 px
  const std::vector<TagDetection> moved = found;
  const std::vector<CornerFit> fits = refine_tag_corners(image, "tag36h11", camera, found);
  EXPECT_FALSE(fits[0].refined);
  EXPECT_GT(fits[0].shift_px, 1.5);
  EXPECT_EQ(found[0].corners[0], moved[0].corners[0]);
}

// The case: the table frame's heading from one 5 cm reference tag about 1 m away. Its heading error adds to
// every link's, so both tags' in-plane angles must be good to well under 0.1 deg.
TEST(Refinement, ReadsLinksWithinATenthOfADegreeFromOneSmallReferenceTag) {
  auto object = articulated::load_object_description(testing::data_path("seven_links.json"));
  object.reference_tag_id = 0;
  object.object.base = {-0.3, 0.12, 0};
  const std::vector<double> shape{0.4, -0.7, 270.6, 269.2, 0.8, 90.3, 89.5};
  CameraDescription camera = load_camera_description(testing::data_path("camera_tilted.json"));
  camera.pose = look_at({0.1, -0.5, 0.88}, {-0.05, 0.0, 0});
  RenderOptions render = testing::quick_render(4, 21);
  render.blur_sigma_px = 0.7;
  render.contrast = 0.8;
  const cv::Mat image = render_scene(make_scene(object, shape), camera, render);
  camera.pose_from_reference_tag = true;
  PerceptionOptions options;
  options.granularity_deg = 30;
  auto errors = [&](bool refine) {
    options.refine_corners = refine;
    const Perception p = perceive(image, object, camera, options);
    std::vector<double> e;
    for (std::size_t i = 0; i < shape.size(); ++i)
      e.push_back(std::abs(std::remainder(p.links[i].absolute_deg - shape[i], 360.0)));
    std::sort(e.begin(), e.end());
    return e;
  };
  const std::vector<double> refined = errors(true), detected = errors(false);
  EXPECT_LT(refined[3], 0.1) << "median; the detector's corners give " << detected[3];
  EXPECT_LT(refined.back(), 0.3);
  EXPECT_LT(refined[3], detected[3]);
}

}  // namespace
}  // namespace artiplan::perception
