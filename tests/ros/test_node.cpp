// artiplan_node against a real rosmaster and the stand-in for Baxter, driven through ROS messages only.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "artiplan/articulated/object_file.hpp"
#include "artiplan/perception/camera.hpp"
#include "artiplan/pipeline/loop.hpp"
#include "artiplan/robot/scene.hpp"
#include "artiplan/robot/urdf.hpp"
#include "fake_baxter.hpp"
#include "support/node_client.hpp"
#include "support/ros_environment.hpp"

namespace artiplan::ros::testing {
namespace {

using nlohmann::json;
const std::string source = ARTIPLAN_SOURCE_DIR;

pipeline::LoopConfig three_links() {
  pipeline::LoopConfig config;
  config.object = articulated::load_object_description(source + "/tests/data/pipeline/three_links.json");
  config.camera = perception::load_camera_description(source + "/tests/data/pipeline/camera_wide.json");
  config.scene = robot::load_scene(source + "/tests/data/pipeline/scene_near.json");
  config.arms = robot::make_arms(robot::RobotModel::from_file(source + "/robots/baxter.urdf"), config.scene);
  return config;
}

// Every test here runs against the master.
class RosNode : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { start_master(); }
};

// The node as a child process, its parameters set on the master first (as a launch file would).
struct NodeUnderTest {
  std::string name;
  std::string report;
  std::unique_ptr<ChildProcess> process;

  explicit NodeUnderTest(const std::string& tag, double timeout_s, bool camera_info = false)
      : name("/artiplan_node_" + tag) {
    report = std::filesystem::temp_directory_path() / ("artiplan-ros-report-" + tag + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(report);
    set_parameter(name + "/object", source + "/tests/data/pipeline/three_links.json");
    // With CameraInfo, the camera file's intrinsics and image size are wrong: only the calibration makes it work.
    set_parameter(name + "/camera", camera_info ? source + "/tests/ros/data/camera_uncalibrated.json"
                                                : source + "/tests/data/pipeline/camera_wide.json");
    if (camera_info) set_parameter(name + "/camera_info_topic", std::string("/cameras/head_camera/camera_info"));
    set_parameter(name + "/scene", source + "/tests/data/pipeline/scene_near.json");
    set_parameter(name + "/robot", source + "/robots/baxter.urdf");
    set_parameter(name + "/domains", source + "/domains");
    set_parameter(name + "/granularity", 90);
    set_parameter(name + "/model", std::string("conditional"));
    set_parameter(name + "/time_limit", 20.0);
    set_parameter(name + "/timeout", timeout_s);
    set_parameter(name + "/report_directory", report);
    process = std::make_unique<ChildProcess>(std::vector<std::string>{ARTIPLAN_NODE_PATH, "__name:=" + name.substr(1)});
  }
  ~NodeUnderTest() {
    process->stop();
    std::filesystem::remove_all(report);
  }
  GoalRun run(const std::vector<double>& goal_deg, double deadline_s, bool cancel_after_first_step = false) {
    NodeClient client(name);
    if (!client.wait_for_server(10)) {
      ADD_FAILURE() << "the node offers no " << name << "/execute_goal:\n" << process->output();
      return {};
    }
    return client.execute(goal_deg, deadline_s, cancel_after_first_step);
  }
};

json read_json(const std::filesystem::path& path) {
  std::ifstream in(path);
  return json::parse(in);
}

std::vector<double> joints_of(const json& joints, const std::vector<std::string>& names) {
  std::vector<double> q;
  for (const std::string& name : names) q.push_back(joints.at(name).get<double>());
  return q;
}

TEST_F(RosNode, ReachesTheGoalReplansAfterADisturbanceAndSendsTheTargetsAsTrajectories) {
  const pipeline::LoopConfig config = three_links();
  FakeBaxterOptions options;
  options.disturbances.push_back({1, 3, -90});  // after the first rotation, l3 is knocked back by 90°
  CameraCalibration calibration;                // the camera's true intrinsics, as the camera would publish them
  calibration.width = config.camera.width;
  calibration.height = config.camera.height;
  calibration.k = {config.camera.fx, 0, config.camera.cx, 0, config.camera.fy, config.camera.cy, 0, 0, 1};
  calibration.d.assign(config.camera.distortion.begin(), config.camera.distortion.end());
  options.ros.camera_info = calibration;
  FakeBaxter baxter(config, {0, 90, 180}, options);
  NodeUnderTest node("e2e", 5, true);
  const GoalRun run = node.run({90, 0, 270}, 60);

  ASSERT_TRUE(run.answered) << node.process->output();
  EXPECT_EQ(run.state, "SUCCEEDED") << run.result.message << "\n" << node.process->output();
  EXPECT_TRUE(run.result.goal_reached);
  EXPECT_EQ(run.result.code, 0);
  EXPECT_EQ(run.result.final_steps, (std::vector<int>{1, 0, 3}));
  // The world itself is at the goal: the grippers turned the links.
  EXPECT_EQ(pipeline::to_steps(baxter.world(), 90), (std::vector<int>{1, 0, 3}));
  EXPECT_EQ(baxter.empty_grasps(), 0U);

  // The disturbance was seen after the first step, and a second plan made from what the camera showed.
  ASSERT_FALSE(run.feedback.empty());
  EXPECT_FALSE(run.feedback.front().agrees);
  EXPECT_TRUE(run.feedback.front().replanned);
  EXPECT_GE(run.result.replans, 1U);
  ASSERT_GE(run.plans.size(), 2U);
  EXPECT_EQ(run.plans[0].from_steps, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(run.plans[1].replan, 1U);
  EXPECT_EQ(run.plans[1].from_steps, run.feedback.front().perceived_steps);
  EXPECT_EQ(run.feedback.size(), run.result.executed_steps);
  EXPECT_EQ(baxter.rotations(), run.result.executed_steps);

  // Every recorded trajectory point is a joint target of targets.json, in order: per executed step, the holding
  // arm's pose, then the rotating arm's waypoints.
  std::map<std::string, std::vector<std::vector<double>>> expected, recorded;
  std::map<std::size_t, std::size_t> steps_done;  // plan → steps executed from it
  std::ifstream log(std::filesystem::path(node.report) / "log.jsonl");
  std::string line;
  std::size_t logged = 0;
  while (std::getline(log, line)) {
    const json entry = json::parse(line);
    const std::size_t plan = entry.at("plan").get<std::size_t>();
    const json targets = read_json(std::filesystem::path(node.report) /
                                   (plan == 0 ? "targets.json" : "targets-" + std::to_string(plan) + ".json"));
    std::map<std::string, std::vector<std::string>> names;
    for (const json& arm : targets.at("arms")) names[arm.at("name")] = arm.at("joints").get<std::vector<std::string>>();
    const json& step = targets.at("steps").at(steps_done[plan]++);
    const std::string holder = step.at("holding").at("arm");
    expected[holder].push_back(joints_of(step.at("holding").at("joints"), names[holder]));
    const std::string mover = step.at("rotating").at("arm");
    for (const json& w : step.at("rotating").at("waypoints"))
      expected[mover].push_back(joints_of(w.at("joints"), names[mover]));
    ++logged;
  }
  EXPECT_EQ(logged, run.result.executed_steps);
  const std::map<std::string, double> velocity{{"s0", 1.5}, {"s1", 1.5}, {"e0", 1.5}, {"e1", 1.5},
                                               {"w0", 4.0}, {"w1", 4.0}, {"w2", 4.0}};  // Baxter's URDF
  EXPECT_GE(run.result.executed_steps, 3U);
  for (const RecordedGoal& goal : baxter.goals()) {
    const JointTrajectory& t = goal.trajectory;
    ASSERT_EQ(t.positions.size(), t.times_s.size());
    for (std::size_t i = 0; i < t.positions.size(); ++i) {
      recorded[goal.arm].push_back(t.positions[i]);
      // Times grow, and no joint is asked to move faster than its limit (from the previous point of the goal; the
      // tolerance covers ros::Duration's rounding to nanoseconds).
      if (i == 0) continue;
      const double dt = t.times_s[i] - t.times_s[i - 1];
      ASSERT_GT(dt, 0);
      for (std::size_t j = 0; j < t.joint_names.size(); ++j)
        EXPECT_LE(std::abs(t.positions[i][j] - t.positions[i - 1][j]) / dt,
                  velocity.at(t.joint_names[j].substr(t.joint_names[j].size() - 2)) * (1 + 1e-6))
            << t.joint_names[j];
    }
  }
  for (const std::string arm : {"left", "right"}) {
    ASSERT_EQ(recorded[arm].size(), expected[arm].size()) << arm;
    for (std::size_t i = 0; i < expected[arm].size(); ++i)
      for (std::size_t j = 0; j < expected[arm][i].size(); ++j)
        EXPECT_NEAR(recorded[arm][i][j], expected[arm][i][j], 1e-9) << arm << " point " << i;
  }
}

TEST_F(RosNode, ACancelledGoalStopsAfterTheCurrentStep) {
  const pipeline::LoopConfig config = three_links();
  FakeBaxter baxter(config, {0, 90, 180});
  NodeUnderTest node("cancel", 5);
  const GoalRun run = node.run({90, 0, 270}, 30, true);
  ASSERT_TRUE(run.answered);
  EXPECT_EQ(run.state, "PREEMPTED") << run.result.message;
  // The cancel travels while the next step may already run: the node stops after the step it is in.
  const std::string said = "the goal was cancelled after step ";
  const std::size_t at = run.result.message.find(said);
  ASSERT_NE(at, std::string::npos) << run.result.message;
  const std::size_t stopped_after = std::stoul(run.result.message.substr(at + said.size()));
  EXPECT_GE(stopped_after, 1U);
  EXPECT_EQ(baxter.rotations(), stopped_after);
  ASSERT_FALSE(run.plans.empty());
  EXPECT_LT(stopped_after, run.plans[0].actions.size()) << "the goal was not cut short";
}

// Each failure ends the goal with a message naming what is missing, well within the deadline.
GoalRun run_failing(const std::string& tag, FakeBaxterOptions options) {
  const pipeline::LoopConfig config = three_links();
  FakeBaxter baxter(config, {0, 90, 180}, options);
  NodeUnderTest node(tag, 2.0);  // long enough for the servers that are there, on a loaded machine
  GoalRun run = node.run({90, 0, 270}, 30);
  EXPECT_TRUE(run.answered);
  EXPECT_EQ(run.state, "ABORTED");
  EXPECT_FALSE(run.result.goal_reached);
  EXPECT_EQ(run.result.code, 9);  // Code::aborted
  EXPECT_LT(run.seconds, 10);
  EXPECT_EQ(node.process->wait(0), std::nullopt) << "the node stays up after a failed goal";
  return run;
}

TEST_F(RosNode, FailsClearlyWhenTheCameraIsSilent) {
  FakeBaxterOptions options;
  options.ros.camera = false;
  const GoalRun run = run_failing("silent", options);
  EXPECT_NE(run.result.message.find("no image on /cameras/head_camera/image within 2 s"), std::string::npos)
      << run.result.message;
}

TEST_F(RosNode, FailsClearlyWhenATrajectoryServerIsMissing) {
  FakeBaxterOptions options;
  options.ros.trajectory_servers = false;
  const GoalRun run = run_failing("noserver", options);
  EXPECT_NE(run.result.message.find("no action server /robot/limb/left/follow_joint_trajectory"), std::string::npos)
      << run.result.message;
}

TEST_F(RosNode, FailsClearlyWhenTheRobotIsNotEnabled) {
  FakeBaxterOptions options;
  options.ros.enabled = false;
  const GoalRun run = run_failing("disabled", options);
  EXPECT_NE(run.result.message.find("the robot is not enabled (/robot/state: enabled false"), std::string::npos)
      << run.result.message;
}

TEST_F(RosNode, ExitsWithAClearMessageWhenTheMasterIsUnreachable) {
  const std::string nowhere = "http://127.0.0.1:" + std::to_string(free_port());
  ChildProcess node({ARTIPLAN_NODE_PATH}, {"ROS_MASTER_URI=" + nowhere});
  const std::optional<int> code = node.wait(10);
  ASSERT_TRUE(code.has_value()) << "the node hangs without a master";
  EXPECT_EQ(*code, 9);
  EXPECT_NE(node.output().find("no ROS master at " + nowhere), std::string::npos) << node.output();
}

TEST_F(RosNode, ExitsWithBadInputWhenAParameterIsMissing) {
  ChildProcess node({ARTIPLAN_NODE_PATH, "__name:=artiplan_node_unset"});
  const std::optional<int> code = node.wait(10);
  ASSERT_TRUE(code.has_value());
  EXPECT_EQ(*code, 2);
  EXPECT_NE(node.output().find("the parameter /artiplan_node_unset/object is not set"), std::string::npos)
      << node.output();
}

}  // namespace
}  // namespace artiplan::ros::testing
