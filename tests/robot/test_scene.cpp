// The scene file: defaults, every field, and errors that name the field.
#include <gtest/gtest.h>

#include "artiplan/robot/scene.hpp"

namespace artiplan::robot {
namespace {

std::string error_of(const std::string& json_text) {
  try {
    (void)parse_scene(json_text, "scene.json");
  } catch (const SceneError& error) {
    return error.what();
  }
  return "";
}

TEST(Scene, DefaultsMatchTheSimulatedTable) {
  const Scene scene = parse_scene("{}", "empty.json");
  EXPECT_DOUBLE_EQ(scene.table.z, -0.155);
  EXPECT_GE(scene.table.x, 0.6);
  EXPECT_LE(scene.table.x, 0.7);
  EXPECT_FALSE(scene.object_base.has_value());
  ASSERT_EQ(scene.arms.size(), 2u);
  EXPECT_EQ(scene.arms[0].tip_link, "left_gripper");
  EXPECT_EQ(scene.arms[1].tip_link, "right_gripper");
  // untuck, mirrored for the right arm
  EXPECT_EQ(scene.arms[0].start[0], (std::pair<std::string, double>{"left_s0", -0.08}));
  EXPECT_EQ(scene.arms[1].start[0], (std::pair<std::string, double>{"right_s0", 0.08}));
  EXPECT_EQ(scene.arms[1].start[1], (std::pair<std::string, double>{"right_s1", -1.0}));
}

TEST(Scene, ReadsEveryFieldAndWritesItBack) {
  const std::string text = R"({
    "table": {"x": 0.7, "y": -0.05, "z": -0.17, "yaw_deg": 10},
    "object_base": {"x": 0.02, "y": -0.2, "theta_deg": 90},
    "grasp": {"height": 0.02, "approach_height": 0.12, "arc_step_deg": 3, "max_joint_step": 0.4},
    "arms": [
      {"name": "a", "base_link": "world", "tip_link": "tool_a", "start": {"j1": 0.5}},
      {"name": "b", "base_link": "world", "tip_link": "tool_b"}
    ]})";
  const Scene scene = parse_scene(text, "s.json");
  EXPECT_DOUBLE_EQ(scene.table.x, 0.7);
  EXPECT_DOUBLE_EQ(scene.table.yaw_deg, 10);
  ASSERT_TRUE(scene.object_base.has_value());
  EXPECT_DOUBLE_EQ(scene.object_base->theta_deg, 90);
  EXPECT_DOUBLE_EQ(scene.grasp.arc_step_deg, 3);
  EXPECT_DOUBLE_EQ(scene.grasp.max_joint_step, 0.4);
  EXPECT_EQ(scene.arms[0].name, "a");
  EXPECT_EQ(scene.arms[0].start.size(), 1u);
  EXPECT_TRUE(scene.arms[1].start.empty());
  const Scene again = parse_scene(write_scene(scene), "written.json");
  EXPECT_EQ(write_scene(again), write_scene(scene));
}

TEST(Scene, ErrorsNameTheField) {
  EXPECT_NE(error_of("{").find("scene.json: not valid JSON"), std::string::npos);
  EXPECT_EQ(error_of(R"({"tabel": {}})"), "scene.json: tabel: unknown field");
  EXPECT_EQ(error_of(R"({"table": {"z": "low"}})"), "scene.json: table.z: expected a number");
  EXPECT_EQ(error_of(R"({"grasp": {"arc_step_deg": 0}})"), "scene.json: grasp.arc_step_deg: must be positive");
  EXPECT_EQ(error_of(R"({"table": []})"), "scene.json: table: expected an object");
  EXPECT_NE(error_of(R"({"arms": [{"name": "a", "base_link": "b", "tip_link": "c"}]})").find("arms: expected an array of two"),
            std::string::npos);
  EXPECT_EQ(error_of(R"({"arms": [{"name": "a", "base_link": "b"}, {"name": "b", "base_link": "b", "tip_link": "c"}]})"),
            "scene.json: arms[0].tip_link: missing");
  EXPECT_EQ(error_of(R"({"arms": [{"name": "a", "base_link": "b", "tip_link": "c", "start": {"j": true}},
                                  {"name": "b", "base_link": "b", "tip_link": "c"}]})"),
            "scene.json: arms[0].start.j: expected a number");
}

TEST(Scene, UnreadableFileIsNamed) {
  try {
    (void)load_scene("/nonexistent/scene.json");
    FAIL() << "no error";
  } catch (const SceneError& error) {
    EXPECT_NE(std::string(error.what()).find("cannot read scene /nonexistent/scene.json"), std::string::npos);
  }
}

}  // namespace
}  // namespace artiplan::robot
