#include "artiplan/ros/baxter_client.hpp"

#include <actionlib/client/simple_action_client.h>
#include <baxter_core_msgs/AssemblyState.h>
#include <control_msgs/FollowJointTrajectoryAction.h>
#include <control_msgs/GripperCommandAction.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include <condition_variable>
#include <mutex>
#include <sstream>

#include "ros1/image.hpp"

namespace artiplan::ros {

namespace {

using TrajectoryClient = actionlib::SimpleActionClient<control_msgs::FollowJointTrajectoryAction>;
using GripperClient = actionlib::SimpleActionClient<control_msgs::GripperCommandAction>;

// Baxter's gripper_action server reads the position in percent of the opening.
constexpr double gripper_open_percent = 100.0;
constexpr double gripper_closed_percent = 0.0;

std::string seconds(double s) {
  std::ostringstream text;
  text << s << " s";
  return text.str();
}

}  // namespace

struct BaxterClient::Impl {
  struct Limb {
    std::string name, trajectory_name, gripper_name;
    std::unique_ptr<TrajectoryClient> trajectory;
    std::unique_ptr<GripperClient> gripper;
  };

  BaxterTopics topics;
  ::ros::NodeHandle handle;
  std::vector<Limb> limbs;
  ::ros::Subscriber image_subscriber, state_subscriber;

  std::mutex mutex;
  std::condition_variable arrived;
  sensor_msgs::ImageConstPtr last_image;
  baxter_core_msgs::AssemblyStateConstPtr last_state;

  Limb& limb(const std::string& name) {
    for (Limb& l : limbs)
      if (l.name == name) return l;
    throw std::invalid_argument("no limb '" + name + "'");
  }

  template <typename Ready>
  bool wait_for(Ready ready) {
    std::unique_lock<std::mutex> lock(mutex);
    return arrived.wait_for(lock, std::chrono::duration<double>(topics.timeout_s), ready);
  }

  std::string resolved(const std::string& topic) const { return handle.resolveName(topic); }
};

BaxterClient::BaxterClient(BaxterTopics topics, const std::vector<std::string>& arms)
    : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  d.topics = std::move(topics);
  for (const std::string& arm : arms) {
    Impl::Limb l;
    l.name = arm;
    l.trajectory_name = d.resolved(d.topics.limb_namespace + arm + "/follow_joint_trajectory");
    l.gripper_name = d.resolved(d.topics.gripper_namespace + arm + "_gripper/gripper_action");
    l.trajectory = std::make_unique<TrajectoryClient>(l.trajectory_name, false);
    l.gripper = std::make_unique<GripperClient>(l.gripper_name, false);
    d.limbs.push_back(std::move(l));
  }
  d.image_subscriber =
      d.handle.subscribe<sensor_msgs::Image>(d.topics.image_topic, 2, [&d](const sensor_msgs::ImageConstPtr& m) {
        {
          std::lock_guard<std::mutex> lock(d.mutex);
          d.last_image = m;
        }
        d.arrived.notify_all();
      });
  d.state_subscriber = d.handle.subscribe<baxter_core_msgs::AssemblyState>(
      d.topics.state_topic, 1, [&d](const baxter_core_msgs::AssemblyStateConstPtr& m) {
        {
          std::lock_guard<std::mutex> lock(d.mutex);
          d.last_state = m;
        }
        d.arrived.notify_all();
      });
}

BaxterClient::~BaxterClient() = default;

void BaxterClient::check_ready() {
  Impl& d = *impl_;
  const std::string state_topic = d.resolved(d.topics.state_topic);
  if (!d.wait_for([&d] { return d.last_state != nullptr; }))
    throw RosError(RosError::Kind::topic_silent, "no robot state on " + state_topic + " within " +
                                                     seconds(d.topics.timeout_s) +
                                                     ": is the robot (or its simulator) running?");
  baxter_core_msgs::AssemblyState state;
  {
    std::lock_guard<std::mutex> lock(d.mutex);
    state = *d.last_state;
  }
  if (!state.enabled || state.stopped || state.error)
    throw RosError(RosError::Kind::robot_not_enabled, std::string("the robot is not enabled (") + state_topic +
                                                          ": enabled " + (state.enabled ? "true" : "false") +
                                                          ", stopped " + (state.stopped ? "true" : "false") +
                                                          ", error " + (state.error ? "true" : "false") +
                                                          "): enable it with `rosrun baxter_tools enable_robot.py -e`");
  for (Impl::Limb& l : d.limbs) {
    if (!l.trajectory->waitForServer(::ros::Duration(d.topics.timeout_s)))
      throw RosError(RosError::Kind::server_missing, "no action server " + l.trajectory_name + " within " +
                                                         seconds(d.topics.timeout_s) +
                                                         ": start Baxter's joint_trajectory_action_server.py");
    if (!l.gripper->waitForServer(::ros::Duration(d.topics.timeout_s)))
      throw RosError(RosError::Kind::server_missing, "no action server " + l.gripper_name + " within " +
                                                         seconds(d.topics.timeout_s) +
                                                         ": start Baxter's gripper_action_server.py");
  }
}

void BaxterClient::follow(const std::string& arm, const JointTrajectory& trajectory) {
  Impl& d = *impl_;
  Impl::Limb& l = d.limb(arm);
  if (trajectory.positions.empty()) return;
  control_msgs::FollowJointTrajectoryGoal goal;
  goal.trajectory.joint_names = trajectory.joint_names;  // header.stamp 0: start now
  for (std::size_t i = 0; i < trajectory.positions.size(); ++i) {
    trajectory_msgs::JointTrajectoryPoint point;
    point.positions = trajectory.positions[i];
    point.time_from_start = ::ros::Duration(trajectory.times_s.at(i));
    goal.trajectory.points.push_back(point);
  }
  const double wait = trajectory.times_s.back() + d.topics.execution_margin_s;
  const actionlib::SimpleClientGoalState state = l.trajectory->sendGoalAndWait(goal, ::ros::Duration(wait));
  const auto result = l.trajectory->getResult();
  if (state != actionlib::SimpleClientGoalState::SUCCEEDED)
    throw RosError(RosError::Kind::execution_failed,
                   l.trajectory_name + ": the trajectory goal ended " + state.toString() +
                       (result && !result->error_string.empty() ? " (" + result->error_string + ")" : "") +
                       (state == actionlib::SimpleClientGoalState::PREEMPTED ? " after waiting " + seconds(wait) : ""));
  if (result && result->error_code != control_msgs::FollowJointTrajectoryResult::SUCCESSFUL)
    throw RosError(
        RosError::Kind::execution_failed,
        l.trajectory_name + ": error_code " + std::to_string(result->error_code) + " " + result->error_string);
}

void BaxterClient::grip(const std::string& arm, bool closed) {
  Impl& d = *impl_;
  Impl::Limb& l = d.limb(arm);
  control_msgs::GripperCommandGoal goal;
  goal.command.position = closed ? gripper_closed_percent : gripper_open_percent;
  goal.command.max_effort = -1;  // the gripper's own holding force
  const actionlib::SimpleClientGoalState state = l.gripper->sendGoalAndWait(goal, ::ros::Duration(d.topics.timeout_s));
  if (state != actionlib::SimpleClientGoalState::SUCCEEDED)
    throw RosError(RosError::Kind::execution_failed, l.gripper_name + ": the gripper goal (" +
                                                         (closed ? "close" : "open") + ") ended " + state.toString());
}

cv::Mat BaxterClient::next_image() {
  Impl& d = *impl_;
  const ::ros::Time asked = ::ros::Time::now();
  if (!d.wait_for([&] { return d.last_image && d.last_image->header.stamp >= asked; }))
    throw RosError(RosError::Kind::topic_silent, "no image on " + d.resolved(d.topics.image_topic) + " within " +
                                                     seconds(d.topics.timeout_s) +
                                                     " (is the camera open and publishing?)");
  sensor_msgs::ImageConstPtr image;
  {
    std::lock_guard<std::mutex> lock(d.mutex);
    image = d.last_image;
  }
  try {
    return to_mat(*image);
  } catch (const std::invalid_argument& e) {
    throw RosError(RosError::Kind::execution_failed, d.resolved(d.topics.image_topic) + ": " + e.what());
  }
}

std::optional<CameraCalibration> BaxterClient::camera_calibration() {
  Impl& d = *impl_;
  if (d.topics.camera_info_topic.empty()) return std::nullopt;
  const auto info = ::ros::topic::waitForMessage<sensor_msgs::CameraInfo>(d.topics.camera_info_topic, d.handle,
                                                                          ::ros::Duration(d.topics.timeout_s));
  if (!info)
    throw RosError(RosError::Kind::topic_silent, "no camera calibration on " + d.resolved(d.topics.camera_info_topic) +
                                                     " within " + seconds(d.topics.timeout_s));
  CameraCalibration calibration;
  calibration.width = static_cast<int>(info->width);
  calibration.height = static_cast<int>(info->height);
  for (std::size_t i = 0; i < 9; ++i) calibration.k[i] = info->K[i];
  calibration.d = info->D;
  return calibration;
}

}  // namespace artiplan::ros
