#include "baxter_stand_in.hpp"

#include <actionlib/server/simple_action_server.h>
#include <baxter_core_msgs/AssemblyState.h>
#include <control_msgs/FollowJointTrajectoryAction.h>
#include <control_msgs/GripperCommandAction.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>

#include <atomic>
#include <mutex>
#include <thread>

#include "ros1/image.hpp"

namespace artiplan::ros::testing {

namespace {
using TrajectoryServer = actionlib::SimpleActionServer<control_msgs::FollowJointTrajectoryAction>;
using GripperServer = actionlib::SimpleActionServer<control_msgs::GripperCommandAction>;
}  // namespace

struct BaxterStandIn::Impl {
  StandInOptions options;
  StandInHooks hooks;
  ::ros::NodeHandle handle;
  ::ros::Publisher state_publisher, image_publisher, info_publisher;
  std::vector<std::unique_ptr<TrajectoryServer>> trajectory_servers;
  std::vector<std::unique_ptr<GripperServer>> gripper_servers;
  mutable std::mutex mutex;
  std::vector<RecordedGoal> goals;
  std::atomic<bool> stop{false};
  std::thread camera;

  void on_trajectory(TrajectoryServer& server, const std::string& arm,
                     const control_msgs::FollowJointTrajectoryGoalConstPtr& goal) {
    RecordedGoal recorded;
    recorded.arm = arm;
    recorded.trajectory.joint_names = goal->trajectory.joint_names;
    for (const trajectory_msgs::JointTrajectoryPoint& p : goal->trajectory.points) {
      recorded.trajectory.positions.push_back(p.positions);
      recorded.trajectory.times_s.push_back(p.time_from_start.toSec());
    }
    {
      std::lock_guard<std::mutex> lock(mutex);
      goals.push_back(recorded);
    }
    control_msgs::FollowJointTrajectoryResult result;
    const std::string error = hooks.on_trajectory ? hooks.on_trajectory(arm, recorded.trajectory) : "";
    if (!error.empty()) {
      result.error_code = control_msgs::FollowJointTrajectoryResult::INVALID_JOINTS;
      result.error_string = error;
      server.setAborted(result, error);
      return;
    }
    result.error_code = control_msgs::FollowJointTrajectoryResult::SUCCESSFUL;
    server.setSucceeded(result);
  }

  void on_gripper(GripperServer& server, const std::string& arm, const control_msgs::GripperCommandGoalConstPtr& goal) {
    const bool closed = goal->command.position < 50;  // percent of the opening
    if (hooks.on_gripper) hooks.on_gripper(arm, closed);
    control_msgs::GripperCommandResult result;
    result.position = closed ? 0 : 100;
    result.reached_goal = true;
    server.setSucceeded(result);
  }

  // Stamped before the scene is read: an image stamped after a step's last result shows the world after it.
  void camera_loop() {
    while (!stop) {
      const ::ros::Time stamp = ::ros::Time::now();
      sensor_msgs::Image image = to_message(hooks.render());
      image.header.stamp = stamp;
      image.header.frame_id = "head_camera";
      image_publisher.publish(image);
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }
};

BaxterStandIn::BaxterStandIn(StandInOptions options, StandInHooks hooks) : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  d.options = std::move(options);
  d.hooks = std::move(hooks);
  d.state_publisher = d.handle.advertise<baxter_core_msgs::AssemblyState>("/robot/state", 1, true);
  baxter_core_msgs::AssemblyState state;
  state.enabled = d.options.enabled;
  state.ready = d.options.enabled;
  d.state_publisher.publish(state);
  for (const std::string& arm : d.options.arms) {
    if (d.options.trajectory_servers) {
      d.trajectory_servers.push_back(
          std::make_unique<TrajectoryServer>(d.handle, "/robot/limb/" + arm + "/follow_joint_trajectory", false));
      TrajectoryServer* server = d.trajectory_servers.back().get();
      server->registerGoalCallback([&d, server, arm] {
        // Accept and answer at once (a goal's execution is instantaneous here).
        const auto goal = server->acceptNewGoal();
        d.on_trajectory(*server, arm, goal);
      });
      server->start();
    }
    if (d.options.gripper_servers) {
      d.gripper_servers.push_back(
          std::make_unique<GripperServer>(d.handle, "/robot/end_effector/" + arm + "_gripper/gripper_action", false));
      GripperServer* server = d.gripper_servers.back().get();
      server->registerGoalCallback([&d, server, arm] {
        const auto goal = server->acceptNewGoal();
        d.on_gripper(*server, arm, goal);
      });
      server->start();
    }
  }
  if (d.options.camera_info) {
    d.info_publisher = d.handle.advertise<sensor_msgs::CameraInfo>("/cameras/head_camera/camera_info", 1, true);
    sensor_msgs::CameraInfo info;
    info.width = static_cast<unsigned>(d.options.camera_info->width);
    info.height = static_cast<unsigned>(d.options.camera_info->height);
    for (std::size_t i = 0; i < 9; ++i) info.K[i] = d.options.camera_info->k[i];
    info.D = d.options.camera_info->d;
    info.distortion_model = "plumb_bob";
    d.info_publisher.publish(info);
  }
  if (d.options.camera) {
    d.image_publisher = d.handle.advertise<sensor_msgs::Image>("/cameras/head_camera/image", 2);
    d.camera = std::thread([&d] { d.camera_loop(); });
  }
}

BaxterStandIn::~BaxterStandIn() {
  impl_->stop = true;
  if (impl_->camera.joinable()) impl_->camera.join();
  for (auto& s : impl_->trajectory_servers) s->shutdown();
  for (auto& s : impl_->gripper_servers) s->shutdown();
}

std::vector<RecordedGoal> BaxterStandIn::goals() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->goals;
}

}  // namespace artiplan::ros::testing
