// plan-solve targets: plan → joint targets, exit codes and messages.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "run_command.hpp"

#ifdef ARTIPLAN_HAVE_ROBOT

namespace {

using artiplan::testing::run_plan_solve;
using artiplan::testing::slurp;

std::string data(const std::string& name) {
  return "'" + std::string(ARTIPLAN_TEST_DATA_DIR) + "/robot/" + name + "'";
}

std::string inputs(const std::string& scene = "scene-table.json") {
  return "--problem " + data("basic-7joints-90.pddl") + " --plan " + data("plan-7.txt") + " --object " +
         data("toy-7.json") + " --scene " + data(scene);
}

std::filesystem::path temporary(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("artiplan-targets-" + std::to_string(::getpid()) + "-" + name);
}

TEST(CliTargets, WritesTargetsForEveryStep) {
  const auto output = temporary("ok.json");
  const auto result = run_plan_solve("targets " + inputs() + " -o '" + output.string() + "'");
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("targets: 7 steps"), std::string::npos) << result.out;
  const nlohmann::json targets = nlohmann::json::parse(slurp(output));
  std::filesystem::remove(output);
  EXPECT_EQ(targets["format"], "artiplan-targets");
  EXPECT_EQ(targets["robot"], "baxter");
  EXPECT_EQ(targets["feasible"], true);
  ASSERT_EQ(targets["steps"].size(), 7u);

  const nlohmann::json& first = targets["steps"][0];  // (increase-angle l3 l4 j4 d0 d90)
  EXPECT_EQ(first["action"], "increase-angle");
  EXPECT_EQ(first["arguments"], (std::vector<std::string>{"l3", "l4", "j4", "d0", "d90"}));
  EXPECT_EQ(first["joint"], "j4");
  EXPECT_EQ(first["direction"], 1);
  EXPECT_EQ(first["angle_deg"], 90.0);
  EXPECT_EQ(first["holding"]["link"], "l3");
  EXPECT_EQ(first["holding"]["holds"], true);
  EXPECT_EQ(first["holding"]["joints"].size(), 7u);
  EXPECT_EQ(first["rotating"]["link"], "l4");
  EXPECT_NE(first["rotating"]["arm"], first["holding"]["arm"]);

  // l4 starts along +y from the base (0.65, -0.3) of the table frame, 3 links of 13 cm along; the grasp is held off
  // its midpoint (away from j4) to leave room for the holding gripper.
  const nlohmann::json& waypoints = first["rotating"]["waypoints"];
  ASSERT_GE(waypoints.size(), 5u);
  EXPECT_EQ(waypoints[0]["kind"], "pre_grasp");
  EXPECT_EQ(waypoints[0]["gripper"], "open");
  EXPECT_EQ(waypoints[1]["kind"], "grasp");
  EXPECT_EQ(waypoints[1]["gripper"], "closed");
  const auto& grasp = waypoints[1]["pose"]["position"];
  EXPECT_NEAR(grasp[0].get<double>(), 0.65, 1e-3);
  const double along = first["rotating"]["along"].get<double>();
  EXPECT_GT(along, 0.5);
  EXPECT_NEAR(grasp[1].get<double>(), -0.3 + (3 + along) * 0.13, 1e-3);
  EXPECT_NEAR(grasp[2].get<double>(), -0.155 + 0.015, 1e-3);
  // After +90° about j4 (at y = -0.3 + 0.39) l4 points along -x: the grasp is along·0.13 m behind the joint.
  const auto& end = waypoints[waypoints.size() - 3]["pose"]["position"];
  EXPECT_EQ(waypoints[waypoints.size() - 3]["kind"], "arc");
  EXPECT_NEAR(end[0].get<double>(), 0.65 - along * 0.13, 1e-3);
  EXPECT_NEAR(end[1].get<double>(), -0.3 + 0.39, 1e-3);
  EXPECT_EQ(waypoints.back()["kind"], "retreat");
  const std::string arm = first["rotating"]["arm"];
  for (const auto& [joint, angle] : waypoints[1]["joints"].items()) EXPECT_EQ(joint.rfind(arm + "_", 0), 0u) << joint;

  // j1 has nothing upstream to hold.
  const nlohmann::json& fourth = targets["steps"][3];
  EXPECT_EQ(fourth["joint"], "j1");
  EXPECT_TRUE(fourth["holding"]["link"].is_null());
  EXPECT_EQ(fourth["holding"]["holds"], false);
}

TEST(CliTargets, WritesToStandardOutputWithoutOutputOption) {
  const auto result = run_plan_solve("targets " + inputs());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(nlohmann::json::parse(result.out)["steps"].size(), 7u);
}

TEST(CliTargets, ExplicitDomainAndRobot) {
  const std::string source = ARTIPLAN_SOURCE_DIR;
  const auto result =
      run_plan_solve("targets " + inputs() + " --domain '" + source +
                     "/domains/articulated/basic-domain.pddl' --robot '" + source + "/robots/baxter.urdf'");
  EXPECT_EQ(result.exit_code, 0) << result.err;
}

TEST(CliTargets, UnreachableSceneExitsEightNamingStepArmPoseAndReason) {
  const auto output = temporary("far.json");
  const auto result = run_plan_solve("targets " + inputs("scene-far.json") + " -o '" + output.string() + "'");
  EXPECT_EQ(result.exit_code, 8) << result.err;
  EXPECT_NE(result.err.find("step 1 (increase-angle l3 l4 j4 d0 d90)"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("left arm"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("right arm"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("at (1.6"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("out of reach"), std::string::npos) << result.err;
  EXPECT_EQ(result.err.find("step 2 "), std::string::npos) << result.err;
  EXPECT_FALSE(std::filesystem::exists(output));

  const auto all = run_plan_solve("targets " + inputs("scene-far.json") + " --all-infeasible");
  EXPECT_EQ(all.exit_code, 8);
  EXPECT_NE(all.err.find("step 7 (increase-angle l4 l5 j5 d0 d90)"), std::string::npos) << all.err;
}

TEST(CliTargets, BadInputExitsTwo) {
  const auto missing_object = run_plan_solve("targets --problem " + data("basic-7joints-90.pddl") + " --plan " +
                                             data("plan-7.txt") + " --object " + data("nothing.json"));
  EXPECT_EQ(missing_object.exit_code, 2);
  EXPECT_NE(missing_object.err.find("nothing.json"), std::string::npos) << missing_object.err;

  const auto bad_robot = run_plan_solve("targets " + inputs() + " --robot /nonexistent.urdf");
  EXPECT_EQ(bad_robot.exit_code, 2);
  EXPECT_NE(bad_robot.err.find("cannot read URDF /nonexistent.urdf"), std::string::npos) << bad_robot.err;

  const auto other_robot = run_plan_solve("targets " + inputs() + " --robot " + data("planar_arm.urdf"));
  EXPECT_EQ(other_robot.exit_code, 2);
  EXPECT_NE(other_robot.err.find("no link named 'base'"), std::string::npos) << other_robot.err;

  const auto bad_scene = run_plan_solve("targets " + inputs("toy-7.json"));
  EXPECT_EQ(bad_scene.exit_code, 2);
  EXPECT_NE(bad_scene.err.find("unknown field"), std::string::npos) << bad_scene.err;

  const std::string three = std::string(ARTIPLAN_SOURCE_DIR) + "/domains/articulated/basic-3joints-90.pddl";
  const auto wrong_size = run_plan_solve("targets --problem '" + three + "' --plan " + data("plan-7.txt") +
                                         " --object " + data("toy-7.json"));
  EXPECT_EQ(wrong_size.exit_code, 2);
  EXPECT_FALSE(wrong_size.err.empty());
}

}  // namespace

#endif  // ARTIPLAN_HAVE_ROBOT
