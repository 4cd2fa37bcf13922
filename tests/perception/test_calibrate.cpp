// Calibration from rendered views: intrinsics and distortion from a tag board, the pose from the reference tags.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/calib3d.hpp>

#include "artiplan/perception/calibrate.hpp"
#include "artiplan/perception/errors.hpp"
#include "artiplan/perception/render.hpp"
#include "fixtures.hpp"

namespace artiplan::perception {
namespace {

TagBoard board() {
  TagBoard b;
  b.tags = tag_grid(4, 5, 0.045, 0.07, 0);
  return b;
}

// Views of the board from different sides and tilts, 0.55-0.7 m away.
std::vector<cv::Mat> board_views(const CameraDescription& camera) {
  const struct {
    double tilt, azimuth, distance;
  } views[] = {{0, 0, 0.5}, {30, 0, 0.5}, {30, 90, 0.48}, {35, 200, 0.52}, {25, 300, 0.46}, {40, 135, 0.55}};
  std::vector<cv::Mat> images;
  const Scene scene = board_scene(board());
  for (const auto& v : views) {
    const double a = v.azimuth * M_PI / 180, t = v.tilt * M_PI / 180;
    const cv::Vec3d away(std::cos(a), std::sin(a), 0);
    CameraDescription posed = camera;
    posed.pose = look_at(v.distance * (std::sin(t) * away + cv::Vec3d(0, 0, std::cos(t))), {0, 0, 0},
                         std::abs(v.tilt) < 1 ? cv::Vec3d(0, 1, 0) : -away);
    RenderOptions render = testing::quick_render(2, static_cast<std::uint64_t>(v.azimuth) + 1);
    render.supersampling = 1;
    images.push_back(render_scene(scene, posed, render));
  }
  return images;
}

TEST(Calibrate, IntrinsicsAndDistortionFromBoardViews) {
  CameraDescription truth = load_camera_description(testing::data_path("camera_tilted.json"));
  truth.fx = 540;
  truth.fy = 538;
  truth.cx = 322;
  truth.cy = 236;
  truth.distortion = {-0.2, 0.05, 0, 0, 0};
  const IntrinsicsCalibration c = calibrate_intrinsics(board_views(truth), board());
  EXPECT_LT(c.rms_px, 0.5);
  EXPECT_NEAR(c.camera.fx, truth.fx, 0.01 * truth.fx);
  EXPECT_NEAR(c.camera.fy, truth.fy, 0.01 * truth.fy);
  EXPECT_NEAR(c.camera.cx, truth.cx, 4);
  EXPECT_NEAR(c.camera.cy, truth.cy, 4);
  // Where the lens puts a point near the image corner (k1 and k2 trade off against each other; their effect does not).
  std::vector<cv::Point2d> by_truth, by_estimate;
  const std::vector<cv::Point3d> corner{{0.5, 0.38, 1.0}};
  cv::projectPoints(corner, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), cv::Mat(truth.camera_matrix()),
                    cv::Mat(1, 5, CV_64F, truth.distortion.data()), by_truth);
  auto estimate = c.camera.distortion;
  cv::projectPoints(corner, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), cv::Mat(c.camera.camera_matrix()),
                    cv::Mat(1, 5, CV_64F, estimate.data()), by_estimate);
  EXPECT_LT(cv::norm(by_truth[0] - by_estimate[0]), 3.0);  // outside most views: extrapolated
  EXPECT_LT(c.camera.distortion[0], -0.1);
  EXPECT_EQ(c.camera.width, 640);
  EXPECT_TRUE(c.camera.pose_from_reference_tag);
  for (std::size_t used : c.tags_used) EXPECT_GE(used, 10u);
}

TEST(Calibrate, TooFewUsableViews) {
  const CameraDescription camera = load_camera_description(testing::data_path("camera_tilted.json"));
  std::vector<cv::Mat> images = board_views(camera);
  images.resize(2);
  try {
    calibrate_intrinsics(images, board());
    FAIL() << "no error";
  } catch (const PerceptionError& e) {
    EXPECT_EQ(e.kind(), IssueKind::tag_missing);
    EXPECT_NE(std::string(e.what()).find("only 2 of 2 images"), std::string::npos) << e.what();
  }
  images.push_back(cv::Mat(100, 100, CV_8UC1, cv::Scalar(0)));
  EXPECT_THROW(calibrate_intrinsics(images, board()), std::invalid_argument);
}

TEST(Calibrate, PoseFromABoardOnTheTable) {
  CameraDescription camera = load_camera_description(testing::data_path("camera_tilted.json"));
  const cv::Mat image = render_scene(board_scene(board()), camera, testing::quick_render(2, 3));
  CameraDescription unknown = camera;
  unknown.pose.reset();
  const PoseCalibration c = calibrate_pose({image, image}, unknown, "tag36h11", board().tags, {});
  ASSERT_TRUE(c.camera.pose.has_value());
  EXPECT_FALSE(c.camera.pose_from_reference_tag);
  EXPECT_LT(cv::norm(c.camera.pose->centre_in_table() - camera.pose->centre_in_table()), 0.003);
  EXPECT_NEAR(tilt_of(*c.camera.pose), tilt_of(*camera.pose), 0.2);
  EXPECT_EQ(c.frame.frames.size(), 2u);
  EXPECT_EQ(c.frame.frames[0].reference_ids.size(), 20u);
}

TEST(Board, FileAndGrid) {
  const TagBoard b = parse_tag_board(R"({"tag_family": "tag36h11", "grid": {"rows": 2, "columns": 3, "tag_size_m": 0.04,
                                         "pitch_m": 0.06, "first_id": 10},
                                         "tags": [{"id": 3, "x": 0.3, "y": 0, "size_m": 0.05}]})",
                                     "b.json");
  ASSERT_EQ(b.tags.size(), 7u);
  EXPECT_EQ(b.tags[0].id, 3);
  EXPECT_EQ(b.tags[1].id, 10);  // top-left
  EXPECT_DOUBLE_EQ(b.tags[1].x_m, -0.06);
  EXPECT_DOUBLE_EQ(b.tags[1].y_m, 0.03);
  auto error_of = [](const std::string& text) {
    try {
      parse_tag_board(text, "b.json");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error_of(R"({"tags": [{"id": 1, "x": 0}]})").find("b.json: board field 'tags[0].y' is missing"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"tags": [{"id": 1, "x": 0, "y": 0}]})").find("size_m"), std::string::npos);
  EXPECT_NE(
      error_of(R"({"tags": [{"id": 1, "x": 0, "y": 0, "size_m": 0.04}, {"id": 1, "x": 1, "y": 0, "size_m": 0.04}]})")
          .find("appears twice"),
      std::string::npos);
  EXPECT_NE(
      error_of(R"({"tags": [{"id": 1, "x": 0, "y": 0, "size_m": 0.04}, {"id": 2, "x": 0.01, "y": 0, "size_m": 0.04}]})")
          .find("overlap"),
      std::string::npos);
  EXPECT_NE(error_of(R"({"tag_family": "nope", "tags": []})").find("tag_family"), std::string::npos);
}

TEST(CameraFile, ReferenceTagsRoundTrip) {
  const CameraDescription camera = parse_camera_description(R"({"width": 64, "height": 48,
      "intrinsics": {"fx": 50, "fy": 50, "cx": 32, "cy": 24},
      "pose": {"from_reference_tag": true, "reference_tag_size_m": 0.06,
               "reference_tags": [{"id": 1, "x": -0.3, "y": 0.2}, {"id": 2, "x": 0.3, "y": 0.2, "theta_deg": 90, "size_m": 0.05}]}})",
                                                            "ref.json");
  ASSERT_EQ(camera.reference_tags.size(), 2u);
  EXPECT_DOUBLE_EQ(camera.reference_tags[0].size_m, 0.06);
  EXPECT_DOUBLE_EQ(camera.reference_tags[1].theta_deg, 90);
  const CameraDescription again = parse_camera_description(write_camera_description(camera), "again.json");
  ASSERT_EQ(again.reference_tags.size(), 2u);
  EXPECT_DOUBLE_EQ(again.reference_tags[1].x_m, 0.3);
  EXPECT_THROW(
      parse_camera_description(R"({"width": 64, "height": 48, "intrinsics": {"fx": 50, "fy": 50, "cx": 32, "cy": 24},
      "pose": {"from_reference_tag": true, "reference_tags": [{"id": 1, "x": 0, "y": 0}, {"id": 1, "x": 1, "y": 0}]}})",
                               "dup.json"),
      std::invalid_argument);
}

}  // namespace
}  // namespace artiplan::perception
