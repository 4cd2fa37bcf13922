// The table frame from every tag on the table: scenes that reproduce the planar two-fold ambiguity of a lone
// reference tag, several reference tags, and evidence that disagrees.
#include <gtest/gtest.h>

#include <cmath>

#include "artiplan/perception/perceive.hpp"
#include "artiplan/perception/render.hpp"
#include "artiplan/perception/table_frame.hpp"
#include "artiplan/perception/tag_pose.hpp"
#include "fixtures.hpp"

namespace artiplan::perception {
namespace {

const std::vector<double> kShape{0, 0, 270, 270, 0, 90, 90};

double angle_between(const cv::Vec3d& a, const cv::Vec3d& b) {
  return std::acos(std::clamp(a.dot(b) / (cv::norm(a) * cv::norm(b)), -1.0, 1.0)) * 180 / M_PI;
}
cv::Vec3d table_up(const CameraPose& pose) {
  return {pose.rotation(0, 2), pose.rotation(1, 2), pose.rotation(2, 2)};
}

// The paper's 7-link object beside a 5 cm reference tag at the table origin, seen from 1.05 m at `tilt_deg` from
// the side `azimuth_deg`: at (20, 0) and (20, 180) the reference tag's better-fitting pose is the wrong one.
struct AmbiguousScene {
  articulated::ObjectDescription object;
  CameraDescription camera;  // with the true pose
  std::vector<TagDetection> detections;
};

AmbiguousScene ambiguous_scene(double tilt_deg, double azimuth_deg, std::uint64_t seed) {
  AmbiguousScene s;
  s.object = articulated::load_object_description(testing::data_path("seven_links.json"));
  s.object.reference_tag_id = 0;
  s.object.object.base = {-0.25, 0.15, 0};
  s.camera = load_camera_description(testing::data_path("camera_tilted.json"));
  const double a = azimuth_deg * M_PI / 180, t = tilt_deg * M_PI / 180;
  const cv::Vec3d away(std::cos(a), std::sin(a), 0), target(0.05, -0.05, 0);
  s.camera.pose = look_at(target + 1.05 * (std::sin(t) * away + cv::Vec3d(0, 0, std::cos(t))), target, -away);
  RenderOptions render = testing::quick_render(4, seed);
  render.blur_sigma_px = 0.6;
  s.detections = TagDetector("tag36h11").detect(render_scene(make_scene(s.object, kShape), s.camera, render));
  return s;
}

const TagDetection& detection_of(const std::vector<TagDetection>& detections, int id) {
  return *std::find_if(detections.begin(), detections.end(), [id](const TagDetection& d) { return d.id == id; });
}

std::map<int, double> link_tags(const articulated::ObjectDescription& object) {
  std::map<int, double> tags;
  for (const auto& tag : object.tags) tags[tag.tag_id] = object.tag_size_m;
  return tags;
}

class TwoFoldAmbiguity : public ::testing::TestWithParam<double> {};

TEST_P(TwoFoldAmbiguity, AllTagsOnTheTableResolveIt) {
  const AmbiguousScene s = ambiguous_scene(20, GetParam(), 1);
  const cv::Vec3d truth = table_up(*s.camera.pose);
  // The scene reproduces the ambiguity: alone, the reference tag fits its corners better in the wrong pose.
  const auto solutions = tag_pose_solutions(detection_of(s.detections, 0), s.camera, 0.05);
  ASSERT_EQ(solutions.size(), 2u);
  EXPECT_GT(angle_between(table_normal_in_camera(solutions[0]), truth), 25);
  EXPECT_LT(angle_between(table_normal_in_camera(solutions[1]), truth), 5);
  const CameraPose alone =
      camera_pose_from_reference_tag(estimate_tag_pose3(detection_of(s.detections, 0), s.camera, 0.05));
  EXPECT_GT(angle_between(table_up(alone), truth), 25);

  // With the link tags the plane is the one they share.
  const TableFrame frame =
      estimate_table_frame(s.detections, {PlacedTag{0, 0, 0, 0, 0.05}}, link_tags(s.object), s.camera);
  EXPECT_LT(angle_between(table_up(frame.pose), truth), 0.5);
  EXPECT_LT(cv::norm(frame.pose.centre_in_table() - s.camera.pose->centre_in_table()), 0.01);
  EXPECT_EQ(frame.plane_ids.size(), 7u);
  EXPECT_GT(frame.alternative_deg, 25);

  // And the scene reads correctly with the pose taken from the reference tag.
  CameraDescription from_tag = s.camera;
  from_tag.pose.reset();
  from_tag.pose_from_reference_tag = true;
  PerceptionOptions options;
  options.granularity_deg = 30;
  const Perception p = read_configuration(s.detections, s.object, from_tag, options);
  for (std::size_t i = 0; i < kShape.size(); ++i)
    EXPECT_LT(std::abs(std::remainder(p.links[i].absolute_deg - kShape[i], 360.0)), 1.0) << "link l" << i + 1;
  EXPECT_EQ(p.configuration_steps, (std::vector<int>{0, 0, 9, 9, 0, 3, 3}));
  ASSERT_TRUE(p.table_frame.has_value());
}

INSTANTIATE_TEST_SUITE_P(Scenes, TwoFoldAmbiguity, ::testing::Values(0.0, 180.0));

TEST(TableFrame, ALoneSmallTagIsAmbiguousNotGuessed) {
  const AmbiguousScene s = ambiguous_scene(20, 0, 1);
  try {
    estimate_table_frame({detection_of(s.detections, 0)}, {PlacedTag{0, 0, 0, 0, 0.05}}, {}, s.camera);
    FAIL() << "no error";
  } catch (const PerceptionError& e) {
    EXPECT_EQ(e.kind(), IssueKind::table_frame_ambiguous);
    EXPECT_NE(std::string(e.what()).find("ambiguous"), std::string::npos) << e.what();
  }
  try {
    estimate_table_frame(s.detections, {PlacedTag{30, 0, 0, 0, 0.05}}, link_tags(s.object), s.camera);
    FAIL() << "no error";
  } catch (const PerceptionError& e) {
    EXPECT_EQ(e.kind(), IssueKind::reference_tag_missing);
  }
}

// Four 5 cm tags at the corners of a 0.6 × 0.44 m area define the frame; the three-link object lies between them.
CameraDescription corner_camera() {
  CameraDescription camera = load_camera_description(testing::data_path("camera_tilted.json"));
  camera.pose = look_at({0.1, -0.5, 0.85}, {0, 0, 0});
  camera.reference_tags = {
      {20, -0.3, -0.22, 0, 0.05}, {21, 0.3, -0.22, 90, 0.05}, {22, 0.3, 0.22, 180, 0.05}, {23, -0.3, 0.22, 270, 0.05}};
  return camera;
}

TEST(TableFrame, FourCornerTags) {
  const auto object = testing::three_links();
  CameraDescription camera = corner_camera();
  const cv::Mat image = render_scene(make_scene(object, {0, 90, 0}, camera), camera, testing::quick_render(3, 2));
  const auto detections = TagDetector("tag36h11").detect(image);
  // The corner tags alone fix the frame.
  const TableFrame frame = estimate_table_frame(detections, camera.reference_tags, {}, camera);
  EXPECT_EQ(frame.reference_ids.size(), 4u);
  EXPECT_LT(angle_between(table_up(frame.pose), table_up(*camera.pose)), 0.3);
  EXPECT_LT(cv::norm(frame.pose.centre_in_table() - camera.pose->centre_in_table()), 0.005);
  // And perception reads the object in that frame.
  CameraDescription from_tags = camera;
  from_tags.pose.reset();
  from_tags.pose_from_reference_tag = true;
  const Perception p = perceive(image, object, from_tags, {});
  EXPECT_EQ(p.configuration_steps, (std::vector<int>{0, 1, 0}));
  EXPECT_TRUE(p.issues.empty()) << p.issues.front().message;  // the corner tags are not unknown tags
}

TEST(TableFrame, AMovedOrTiltedReferenceTagIsReported) {
  const auto object = testing::three_links();
  CameraDescription camera = corner_camera();
  Scene scene = make_scene(object, {0, 90, 0}, camera);
  for (SceneTag& tag : scene.tags)
    if (tag.id == 22) tag.pose.x -= 0.04;  // moved 4 cm from its place
  auto detections = TagDetector("tag36h11").detect(render_scene(scene, camera, testing::quick_render(3, 2)));
  try {
    estimate_table_frame(detections, camera.reference_tags, link_tags(object), camera);
    FAIL() << "no error";
  } catch (const PerceptionError& e) {
    EXPECT_EQ(e.kind(), IssueKind::table_frame_inconsistent);
    EXPECT_NE(std::string(e.what()).find("reference tag 22"), std::string::npos) << e.what();
  }
  scene = make_scene(object, {0, 90, 0}, camera);
  for (SceneTag& tag : scene.tags)
    if (tag.id == 21) tag.tilt_deg = 45;  // propped up, not on the table
  detections = TagDetector("tag36h11").detect(render_scene(scene, camera, testing::quick_render(3, 2)));
  try {
    estimate_table_frame(detections, camera.reference_tags, link_tags(object), camera);
    FAIL() << "no error";
  } catch (const PerceptionError& e) {
    EXPECT_EQ(e.kind(), IssueKind::table_frame_inconsistent);
    EXPECT_NE(std::string(e.what()).find("reference tag 21"), std::string::npos) << e.what();
  }
}

TEST(TableFrame, SeveralImagesOfAStillCameraAgree) {
  const auto object = testing::three_links();
  CameraDescription camera = corner_camera();
  const Scene scene = make_scene(object, {0, 90, 0}, camera);
  std::vector<std::vector<TagDetection>> frames;
  for (std::uint64_t seed : {4, 5})
    frames.push_back(TagDetector("tag36h11").detect(render_scene(scene, camera, testing::quick_render(3, seed))));
  const FusedTableFrame fused = estimate_table_frame(frames, camera.reference_tags, link_tags(object), camera);
  EXPECT_LT(fused.spread_deg, 0.2);
  EXPECT_LT(cv::norm(fused.pose.centre_in_table() - camera.pose->centre_in_table()), 0.005);
  // The camera bumped between the images.
  CameraDescription bumped = camera;
  bumped.pose = look_at({0.13, -0.5, 0.85}, {0.02, 0, 0});
  frames.push_back(TagDetector("tag36h11").detect(render_scene(scene, bumped, testing::quick_render(3, 6))));
  try {
    estimate_table_frame(frames, camera.reference_tags, link_tags(object), camera);
    FAIL() << "no error";
  } catch (const PerceptionError& e) {
    EXPECT_EQ(e.kind(), IssueKind::table_frame_inconsistent);
    EXPECT_NE(std::string(e.what()).find("image 3"), std::string::npos) << e.what();
  }
}

TEST(TableFrame, ReferenceLayoutDefaults) {
  CameraDescription camera;
  auto layout = reference_layout(camera, 5, 0.04);
  ASSERT_EQ(layout.size(), 1u);
  EXPECT_EQ(layout[0].id, 5);
  EXPECT_DOUBLE_EQ(layout[0].size_m, 0.04);
  camera.reference_tag_size_m = 0.08;
  EXPECT_DOUBLE_EQ(reference_layout(camera, 5, 0.04)[0].size_m, 0.08);
  camera.reference_tags = {{1, 0.1, 0, 0, 0}, {2, -0.1, 0, 0, 0.03}};
  layout = reference_layout(camera, 5, 0.04);
  ASSERT_EQ(layout.size(), 2u);
  EXPECT_DOUBLE_EQ(layout[0].size_m, 0.08);
  EXPECT_DOUBLE_EQ(layout[1].size_m, 0.03);
  EXPECT_TRUE(reference_layout(CameraDescription{}, -1, 0.04).empty());
}

}  // namespace
}  // namespace artiplan::perception
