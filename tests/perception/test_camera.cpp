#include <gtest/gtest.h>

#include <cmath>

#include "artiplan/perception/camera.hpp"
#include "fixtures.hpp"

namespace artiplan::perception {
namespace {

const char* kValid = R"({
  "name": "cam", "width": 640, "height": 480,
  "intrinsics": {"fx": 500, "fy": 510, "cx": 320, "cy": 240},
  "distortion": {"k1": -0.1, "k2": 0.01},
  "pose": {"look_at": {"eye": [0, -0.5, 1.0], "target": [0, 0, 0]}}
})";

std::string error_of(const std::string& text) {
  try {
    parse_camera_description(text, "cam.json");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

std::string without(const std::string& text, const std::string& piece) {
  std::string result = text;
  const auto at = result.find(piece);
  EXPECT_NE(at, std::string::npos) << piece;
  result.erase(at, piece.size());
  return result;
}

TEST(CameraFile, ParsesEveryField) {
  const CameraDescription camera = parse_camera_description(kValid, "cam.json");
  EXPECT_EQ(camera.name, "cam");
  EXPECT_EQ(camera.width, 640);
  EXPECT_EQ(camera.height, 480);
  EXPECT_DOUBLE_EQ(camera.fy, 510);
  EXPECT_DOUBLE_EQ(camera.distortion[0], -0.1);
  EXPECT_DOUBLE_EQ(camera.distortion[4], 0);
  ASSERT_TRUE(camera.pose.has_value());
  const cv::Vec3d centre = camera.pose->centre_in_table();
  EXPECT_NEAR(centre[1], -0.5, 1e-12);
  EXPECT_NEAR(centre[2], 1.0, 1e-12);
  EXPECT_NEAR(tilt_of(*camera.pose), std::atan2(0.5, 1.0) * 180 / M_PI, 1e-9);
  // The target projects to the image centre's ray.
  const cv::Vec3d target = camera.pose->to_camera({0, 0, 0});
  EXPECT_NEAR(target[0], 0, 1e-12);
  EXPECT_NEAR(target[1], 0, 1e-12);
}

TEST(CameraFile, MissingFieldsAreNamed) {
  EXPECT_NE(error_of(without(kValid, R"("width": 640, )")).find("'width' is missing"), std::string::npos);
  EXPECT_NE(error_of(without(kValid, R"("fx": 500, )")).find("'intrinsics.fx' is missing"), std::string::npos);
  EXPECT_NE(error_of(without(kValid, R"(, "target": [0, 0, 0])"))
                .find("cam.json: camera field 'pose.look_at.target' is missing"),
            std::string::npos);
  const std::string no_pose = without(kValid, R"(,
  "pose": {"look_at": {"eye": [0, -0.5, 1.0], "target": [0, 0, 0]}})");
  EXPECT_NE(error_of(no_pose).find("'pose' is missing"), std::string::npos);
  EXPECT_NE(error_of(R"({"width": 10})").find("'height' is missing"), std::string::npos);
}

TEST(CameraFile, WrongValuesAreNamed) {
  std::string text = kValid;
  text.replace(text.find("\"fx\": 500"), 9, "\"fx\": \"a\"");
  EXPECT_NE(error_of(text).find("'intrinsics.fx' must be a number"), std::string::npos);
  text = kValid;
  text.replace(text.find("\"width\": 640"), 12, "\"width\": -3");
  EXPECT_NE(error_of(text).find("'width' must be a positive integer"), std::string::npos);
  text = kValid;
  text.replace(text.find("[0, -0.5, 1.0]"), 14, "[0, 1]");
  EXPECT_NE(error_of(text).find("'pose.look_at.eye' must be an array of 3 numbers"), std::string::npos);
  text = kValid;
  text.replace(text.find("[0, -0.5, 1.0]"), 14, "[0, 0, 0]");
  EXPECT_NE(error_of(text).find("pose.look_at"), std::string::npos);
  EXPECT_NE(error_of("{not json").find("not valid JSON"), std::string::npos);
  EXPECT_NE(error_of(R"({"width": 4, "height": 4, "intrinsics": {"fx": 1, "fy": 1, "cx": 0, "cy": 0},
                        "pose": {"position": [0, 0, 1]}})")
                .find("roll_pitch_yaw_deg"),
            std::string::npos);
}

TEST(CameraFile, UnreadableFileIsBadInput) {
  EXPECT_THROW(load_camera_description(testing::data_path("no_such_camera.json")), std::invalid_argument);
}

TEST(CameraFile, ReferenceTagOnly) {
  const CameraDescription camera = parse_camera_description(R"({"width": 64, "height": 48,
      "intrinsics": {"fx": 50, "fy": 50, "cx": 32, "cy": 24},
      "pose": {"from_reference_tag": true, "reference_tag_size_m": 0.08}})",
                                                            "ref.json");
  EXPECT_TRUE(camera.pose_from_reference_tag);
  EXPECT_FALSE(camera.pose.has_value());
  EXPECT_DOUBLE_EQ(camera.reference_tag_size_m, 0.08);
}

TEST(CameraPose, RollPitchYawMatchesLookAt) {
  const CameraPose down = from_roll_pitch_yaw({0.1, 0.2, 1.0}, 180, 0, 0);
  const CameraPose looking = look_at({0.1, 0.2, 1.0}, {0.1, 0.2, 0}, {0, 1, 0});
  EXPECT_LT(cv::norm(cv::Mat(down.rotation), cv::Mat(looking.rotation)), 1e-12);
  EXPECT_LT(cv::norm(down.translation - looking.translation), 1e-12);
  // Table +x appears to the right, table +y upwards in the image.
  const cv::Vec3d right = down.to_camera({0.2, 0.2, 0}), up = down.to_camera({0.1, 0.3, 0});
  EXPECT_GT(right[0], 0);
  EXPECT_LT(up[1], 0);
}

TEST(CameraPose, TiltKeepsTargetAndDistance) {
  const CameraPose down = look_at({0, 0, 1.0}, {0, 0, 0});
  for (double tilt : {0.0, 15.0, 30.0}) {
    const CameraPose tilted = with_tilt(down, tilt);
    EXPECT_NEAR(tilt_of(tilted), tilt, 1e-9);
    EXPECT_NEAR(cv::norm(tilted.centre_in_table()), 1.0, 1e-9);
    const cv::Vec3d origin = tilted.to_camera({0, 0, 0});
    EXPECT_NEAR(origin[0], 0, 1e-9);
    EXPECT_NEAR(origin[1], 0, 1e-9);
  }
}

TEST(CameraFile, WriteThenParseRoundTrips) {
  const CameraDescription camera = parse_camera_description(kValid, "cam.json");
  const CameraDescription again = parse_camera_description(write_camera_description(camera), "again.json");
  EXPECT_EQ(again.width, camera.width);
  EXPECT_DOUBLE_EQ(again.distortion[0], camera.distortion[0]);
  ASSERT_TRUE(again.pose.has_value());
  EXPECT_LT(cv::norm(cv::Mat(again.pose->rotation), cv::Mat(camera.pose->rotation)), 1e-9);
  EXPECT_LT(cv::norm(again.pose->translation - camera.pose->translation), 1e-9);
}

}  // namespace
}  // namespace artiplan::perception
