#pragma once
// The ROS side of the tests' stand-in for Baxter (C++17, as it includes ROS headers): /robot/state, both limbs'
// FollowJointTrajectory servers (every goal recorded; accepted when its joints are the limb's), both grippers'
// GripperCommand servers, and the head camera publishing at 20 Hz (and its CameraInfo when given). What the goals do to
// the world is the hooks' business (fake_baxter.hpp).

#include <functional>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "artiplan/ros/baxter_client.hpp"

namespace artiplan::ros::testing {

struct StandInOptions {
  bool enabled = true;
  bool trajectory_servers = true;
  bool gripper_servers = true;
  bool camera = true;
  /// Published latched on /cameras/head_camera/camera_info when given.
  std::optional<CameraCalibration> camera_info;
  std::vector<std::string> arms{"left", "right"};
};

struct StandInHooks {
  /// A trajectory goal for `arm`; returns an error text to abort it (INVALID_JOINTS), or "" to accept it.
  std::function<std::string(const std::string& arm, const JointTrajectory& trajectory)> on_trajectory;
  /// A gripper goal for `arm` (closed or opened), done before the goal's result is sent.
  std::function<void(const std::string& arm, bool closed)> on_gripper;
  /// The scene as the camera sees it now.
  std::function<cv::Mat()> render;
};

struct RecordedGoal {
  std::string arm;
  JointTrajectory trajectory;
};

class BaxterStandIn {
 public:
  BaxterStandIn(StandInOptions options, StandInHooks hooks);
  ~BaxterStandIn();
  BaxterStandIn(const BaxterStandIn&) = delete;
  BaxterStandIn& operator=(const BaxterStandIn&) = delete;
  [[nodiscard]] std::vector<RecordedGoal> goals() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace artiplan::ros::testing
