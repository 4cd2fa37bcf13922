#include "artiplan/ros/node.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>

#include "artiplan/articulated/object_file.hpp"
#include "artiplan/pddl/diagnostics.hpp"
#include "artiplan/perception/camera.hpp"
#include "artiplan/perception/errors.hpp"
#include "artiplan/perception/problem.hpp"
#include "artiplan/pipeline/loop.hpp"
#include "artiplan/pipeline/report.hpp"
#include "artiplan/robot/scene.hpp"
#include "artiplan/robot/urdf.hpp"
#include "artiplan/ros/executor.hpp"
#include "artiplan/ros/node_interface.hpp"

namespace artiplan::ros {

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument("cannot read " + path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

struct NodeSettings {
  pipeline::LoopConfig loop;
  RosExecutorOptions executor;
  std::string report_directory;
};

// Everything from the parameter server; bad values are bad input, reported before the node offers anything.
NodeSettings load_settings(const NodeParameters& p) {
  const auto required = [&p](const std::string& name) {
    std::optional<std::string> value = p.text(name);
    if (!value || value->empty()) throw std::invalid_argument("the parameter " + p.resolve(name) + " is not set");
    return *value;
  };
  NodeSettings s;
  pipeline::LoopConfig& c = s.loop;
  c.object = articulated::load_object_description(required("object"));
  c.camera = perception::load_camera_description(required("camera"));
  const std::string scene = p.text("scene").value_or("");
  c.scene = scene.empty() ? robot::Scene{} : robot::load_scene(scene);
  std::string urdf_source = p.text("robot").value_or("");
  std::string urdf_text;
  if (!urdf_source.empty()) {
    urdf_text = read_text(urdf_source);
  } else if (std::optional<std::string> description = p.global_text("/robot_description")) {
    urdf_text = *description;
    urdf_source = "/robot_description";
  } else {
    throw std::invalid_argument("give the robot's URDF with " + p.resolve("robot") +
                                " (a path) or on /robot_description");
  }
  c.arms = robot::make_arms(robot::RobotModel::from_string(urdf_text, urdf_source), c.scene);
  const std::string model = p.text("model").value_or("conditional");
  if (model != "basic" && model != "conditional")
    throw std::invalid_argument(p.resolve("model") + " must be basic or conditional, not " + model);
  c.perception.model = model == "basic" ? articulated::Model::basic : articulated::Model::conditional;
  c.perception.granularity_deg = p.integer("granularity").value_or(90);
  c.search.engine = p.text("engine").value_or("auto");
  c.search.limits.time_seconds = p.number("time_limit").value_or(60.0);
  c.domains_directory = required("domains");
  const int max_replans = p.integer("max_replans").value_or(3);
  if (max_replans < 0) throw std::invalid_argument(p.resolve("max_replans") + " must be >= 0");
  c.max_replans = static_cast<std::size_t>(max_replans);
  c.collision_free = !p.flag("allow_collisions").value_or(false);

  BaxterTopics& t = s.executor.topics;
  t.image_topic = p.text("image_topic").value_or(t.image_topic);
  t.camera_info_topic = p.text("camera_info_topic").value_or("");
  t.state_topic = p.text("state_topic").value_or(t.state_topic);
  t.limb_namespace = p.text("limb_namespace").value_or(t.limb_namespace);
  t.gripper_namespace = p.text("gripper_namespace").value_or(t.gripper_namespace);
  t.timeout_s = p.number("timeout").value_or(t.timeout_s);
  t.execution_margin_s = p.number("execution_margin").value_or(t.execution_margin_s);
  if (!(t.timeout_s > 0) || !(t.execution_margin_s >= 0))
    throw std::invalid_argument(p.resolve("timeout") + " must be > 0 and " + p.resolve("execution_margin") + " >= 0");
  s.executor.velocity_limits = velocity_limits_from_urdf(urdf_text, urdf_source);
  s.report_directory = p.text("report_directory").value_or("");
  return s;
}

// Intrinsics from the camera's own calibration (CameraInfo K and D) replace those of the camera file; the pose on
// the table stays the file's (or the reference tag's).
void apply_calibration(const CameraCalibration& calibration, perception::CameraDescription& camera) {
  camera.width = calibration.width;
  camera.height = calibration.height;
  camera.fx = calibration.k[0];
  camera.fy = calibration.k[4];
  camera.cx = calibration.k[2];
  camera.cy = calibration.k[5];
  camera.distortion = {0, 0, 0, 0, 0};
  for (std::size_t i = 0; i < calibration.d.size() && i < camera.distortion.size(); ++i)
    camera.distortion[i] = calibration.d[i];
}

class Node : public pipeline::LoopObserver {
 public:
  explicit Node(NodeSettings settings) : settings_(std::move(settings)) {
    std::vector<std::string> arm_names;
    for (const robot::Arm& arm : settings_.loop.arms) arm_names.push_back(arm.name);
    executor_ = std::make_unique<RosExecutor>(settings_.executor, arm_names);
    interface_ = std::make_unique<NodeInterface>([this](const std::vector<double>& goal) { return run(goal); });
    interface_->publish_status("idle", "waiting for a goal on " + interface_->action_name(), 0);
  }

  void on_perceived(const perception::Perception& /*perception*/, std::size_t after_step) override {
    interface_->publish_status("planning", "perceived the scene after step " + std::to_string(after_step), 0);
  }
  void on_plan(const pipeline::PlanRecord& plan) override {
    executor_->on_plan(plan);
    PlanMessage message;
    message.replan = static_cast<unsigned>(plan.replan);
    message.from_steps = plan.from_steps;
    for (const articulated::DecodedStep& step : plan.steps) message.actions.push_back(step.action.str());
    message.engine = plan.engine;
    message.optimal_length = static_cast<unsigned>(plan.optimal_length);
    interface_->publish_plan(message);
    interface_->publish_status("executing",
                               std::to_string(plan.steps.size()) + " steps" +
                                   (plan.replan ? " (replan " + std::to_string(plan.replan) + ")" : ""),
                               0);
  }
  void on_step(const pipeline::LogEntry& entry) override {
    StepMessage step;
    step.step = static_cast<unsigned>(entry.step);
    step.plan = static_cast<unsigned>(entry.plan);
    step.action = entry.action;
    step.expected_steps = entry.expected_steps;
    step.perceived_steps = entry.perceived_steps;
    step.agrees = entry.agrees;
    step.replanned = entry.replanned;
    interface_->publish_step(step);
    // A cancelled goal stops between steps: the arms are never left holding the object.
    if (interface_->cancel_requested())
      throw RosError(RosError::Kind::cancelled, "the goal was cancelled after step " + std::to_string(entry.step));
  }

 private:
  GoalOutcome run(const std::vector<double>& goal_deg) {
    std::lock_guard<std::mutex> lock(running_);  // one goal at a time
    GoalOutcome outcome;
    const auto fail = [&](Code code, const std::string& message) {
      std::cerr << "artiplan_node: goal failed: " << message << "\n";
      outcome.goal_reached = false;
      outcome.code = exit_code(code);
      outcome.message = message;
      interface_->publish_status("failed", message, outcome.code);
      return outcome;
    };
    pipeline::LoopConfig config = settings_.loop;
    try {
      interface_->publish_status("checking", "robot state, action servers, camera", 0);
      config.goal_steps = perception::goal_steps_from_angles(goal_deg, config.object.object.num_links(),
                                                             config.perception.granularity_deg);
      if (const std::optional<CameraCalibration> calibration = executor_->camera_calibration())
        apply_calibration(*calibration, config.camera);
      executor_->check_ready();
      interface_->publish_status("perceiving", "the first image", 0);
      const pipeline::LoopResult result = pipeline::run_loop(config, *executor_, this);
      if (!settings_.report_directory.empty()) {
        std::filesystem::create_directories(settings_.report_directory);
        for (const pipeline::ReportFile& file : pipeline::run_report(config, result)) {
          std::ofstream out(std::filesystem::path(settings_.report_directory) / file.name, std::ios::binary);
          out << file.text;
        }
      }
      outcome.replans = static_cast<unsigned>(result.replans);
      outcome.executed_steps = static_cast<unsigned>(result.log.size());
      outcome.final_steps = result.final_steps;
      if (!result.goal_reached) return fail(Code::aborted, result.reason);
      outcome.goal_reached = true;
      outcome.code = exit_code(Code::ok);
      outcome.message = "goal reached after " + std::to_string(result.log.size()) + " steps and " +
                        std::to_string(result.replans) + " replans";
      interface_->publish_status("succeeded", outcome.message, 0);
      return outcome;
    } catch (const RosError& e) {
      return fail(e.code(), e.what());
    } catch (const perception::PerceptionError& e) {
      return fail(Code::perception, std::string("perception: ") + e.what());
    } catch (const pipeline::LoopError& e) {
      return fail(e.code(), e.what());
    } catch (const pddl::PddlError& e) {
      return fail(Code::internal, std::string("a generated problem: ") + e.what());
    } catch (const std::invalid_argument& e) {
      return fail(Code::bad_input, e.what());
    } catch (const std::exception& e) {
      return fail(Code::internal, e.what());
    }
  }

  NodeSettings settings_;
  std::mutex running_;
  std::unique_ptr<RosExecutor> executor_;
  std::unique_ptr<NodeInterface> interface_;
};

}  // namespace

int run_node(int argc, char** argv) {
  init_node(argc, argv, "artiplan_node");
  // Before anything registers with the master: roscpp retries a registration without end.
  if (!master_reachable()) {
    std::cerr << "artiplan_node: no ROS master at " << master_uri()
              << " (set ROS_MASTER_URI, or pass __master:=http://HOST:PORT)\n";
    return exit_code(Code::aborted);
  }
  std::optional<NodeSettings> settings;
  try {
    settings = load_settings(NodeParameters{});
  } catch (const std::exception& e) {
    std::cerr << "artiplan_node: error: " << e.what() << "\n";
    return exit_code(Code::bad_input);
  }
  Node node(std::move(*settings));
  spin_until_shutdown(2);
  return 0;
}

}  // namespace artiplan::ros
