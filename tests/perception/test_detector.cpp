#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "artiplan/perception/render.hpp"
#include "artiplan/perception/tag_detector.hpp"
#include "artiplan/perception/tag_pose.hpp"
#include "fixtures.hpp"

namespace artiplan::perception {
namespace {

TEST(TagFamilies, ImagesHaveTheFamilyGeometry) {
  const TagFamilyInfo info = tag_family_info("tag36h11");
  EXPECT_EQ(info.total_width, 10);
  EXPECT_EQ(info.width_at_border, 8);
  EXPECT_EQ(info.code_count, 587);
  for (const std::string& family : supported_tag_families()) {
    const cv::Mat image = tag_image(family, 3);
    EXPECT_EQ(image.rows, tag_family_info(family).total_width) << family;
    EXPECT_EQ(image.cols, image.rows);
  }
  // Distinct ids give distinct patterns.
  EXPECT_GT(cv::norm(tag_image("tag36h11", 0), tag_image("tag36h11", 1), cv::NORM_L1), 0);
}

TEST(TagFamilies, UnknownFamilyAndIdAreRejected) {
  EXPECT_THROW(TagDetector("tag99h1"), std::invalid_argument);
  EXPECT_THROW(tag_image("tag36h11", 587), std::invalid_argument);
  EXPECT_THROW(tag_image("tag36h11", -1), std::invalid_argument);
}

// One flat tag under an overhead camera: found with its id, corners in the documented order where the camera
// projects them (OpenCV pixel convention), and its pose on the table recovered.
class SingleTag : public ::testing::TestWithParam<std::string> {};

TEST_P(SingleTag, FoundWhereProjected) {
  const std::string family = GetParam();
  const CameraDescription camera = testing::small_camera();
  Scene scene;
  scene.tag_family = family;
  SceneTag tag;
  tag.id = 5;
  tag.size_m = 0.06;
  tag.pose = {0.06, 0.02, 30};
  scene.tags.push_back(tag);
  const cv::Mat image = render_scene(scene, camera, testing::quick_render(0));
  const TagDetector detector(family);
  const std::vector<TagDetection> found = detector.detect(image);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].id, 5);
  const double h = 0.03, c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
  const double local[4][2] = {{-h, -h}, {h, -h}, {h, h}, {-h, h}};  // BL, BR, TR, TL seen from above
  for (int i = 0; i < 4; ++i) {
    const cv::Vec3d p =
        camera.pose->to_camera({0.06 + c * local[i][0] - s * local[i][1], 0.02 + s * local[i][0] + c * local[i][1], 0});
    EXPECT_NEAR(found[0].corners[i].x, camera.fx * p[0] / p[2] + camera.cx, 0.5) << family << " corner " << i;
    EXPECT_NEAR(found[0].corners[i].y, camera.fy * p[1] / p[2] + camera.cy, 0.5) << family << " corner " << i;
  }
  const TablePlaneTag on_table = locate_on_table(found[0], camera, *camera.pose, 0.06);
  EXPECT_NEAR(on_table.pose.x, 0.06, 0.002);
  EXPECT_NEAR(on_table.pose.y, 0.02, 0.002);
  EXPECT_NEAR(on_table.pose.theta_deg, 30, 1.0);
  EXPECT_NEAR(on_table.edge_m, 0.06, 0.002);
  EXPECT_LT(on_table.reprojection_px, 0.5);
  EXPECT_LT(on_table.tilt_deg, 10);
  EXPECT_NEAR(on_table.height_m, 0, 0.02);
}

INSTANTIATE_TEST_SUITE_P(Families, SingleTag, ::testing::ValuesIn(supported_tag_families()));

TEST(TagPose, ReferenceTagGivesTheCameraPose) {
  const CameraDescription camera = testing::small_camera();
  Scene scene;
  SceneTag reference;
  reference.id = 0;
  reference.size_m = 0.1;
  scene.tags.push_back(reference);
  const cv::Mat image = render_scene(scene, camera, testing::quick_render(0));
  const std::vector<TagDetection> found = TagDetector("tag36h11").detect(image);
  ASSERT_EQ(found.size(), 1u);
  const CameraPose pose = camera_pose_from_reference_tag(estimate_tag_pose3(found[0], camera, 0.1));
  const cv::Vec3d centre = pose.centre_in_table(), truth = camera.pose->centre_in_table();
  EXPECT_LT(cv::norm(centre - truth), 0.02);
  EXPECT_LT(cv::norm(cv::Mat(pose.rotation), cv::Mat(camera.pose->rotation)), 0.05);
}

}  // namespace
}  // namespace artiplan::perception
