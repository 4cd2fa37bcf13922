#pragma once
// Baxter's ROS 1 interface as the node uses it, in plain types: the robot's state, each limb's
// FollowJointTrajectory action server, each gripper's GripperCommand action server, and the head camera.
// Every call waits at most its timeout and throws RosError naming what did not answer.
// (C++17: Debian's ROS 1 headers do not compile as C++20, so everything that includes them sits behind this.)

#include <array>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "artiplan/ros/errors.hpp"

namespace artiplan::ros {

struct BaxterTopics {
  std::string image_topic = "/cameras/head_camera/image";  ///< sensor_msgs/Image
  std::string camera_info_topic;                           ///< sensor_msgs/CameraInfo; empty: none
  std::string state_topic = "/robot/state";                ///< baxter_core_msgs/AssemblyState
  std::string limb_namespace = "/robot/limb/";             ///< + arm + "/follow_joint_trajectory"
  std::string gripper_namespace = "/robot/end_effector/";  ///< + arm + "_gripper/gripper_action"
  double timeout_s = 5;                                    ///< the longest wait for a message, a server or a gripper
  double execution_margin_s = 5;  ///< how long a trajectory may run beyond its last point's time
};

/// A joint trajectory for one limb: positions per point (in joint_names' order) and their times from the start.
struct JointTrajectory {
  std::vector<std::string> joint_names;
  std::vector<std::vector<double>> positions;
  std::vector<double> times_s;
};

/// The camera's own calibration (CameraInfo): image size, K row-major, distortion D (plumb bob).
struct CameraCalibration {
  int width = 0, height = 0;
  std::array<double, 9> k{};
  std::vector<double> d;
};

class BaxterClient {
 public:
  /// `arms` name the limbs ("left", "right"). ros::init must have been called and the callbacks spun.
  BaxterClient(BaxterTopics topics, const std::vector<std::string>& arms);
  ~BaxterClient();
  BaxterClient(const BaxterClient&) = delete;
  BaxterClient& operator=(const BaxterClient&) = delete;

  /// The robot reports itself enabled (not stopped, no error) and every action server is up.
  void check_ready();
  /// Sends the trajectory to the limb's server and waits for its success.
  void follow(const std::string& arm, const JointTrajectory& trajectory);
  /// Closes or opens the gripper and waits for the gripper server's success.
  void grip(const std::string& arm, bool closed);
  /// The first image stamped at or after the call.
  cv::Mat next_image();
  /// The calibration from topics.camera_info_topic (std::nullopt when that topic is empty).
  std::optional<CameraCalibration> camera_calibration();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace artiplan::ros
