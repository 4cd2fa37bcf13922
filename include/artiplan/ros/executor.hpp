#pragma once
// The pipeline's Executor over Baxter's ROS 1 interface: each plan step becomes FollowJointTrajectory goals for the
// limbs' action servers and GripperCommand goals for the grippers; capture() takes the next camera image that
// was stamped after the call. It also observes the loop (on_plan) to know each step's joint targets.
// ros::init must have been called, and something must spin the global callback queue (an AsyncSpinner).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "artiplan/pipeline/executor.hpp"
#include "artiplan/pipeline/loop.hpp"
#include "artiplan/ros/baxter_client.hpp"
#include "artiplan/ros/errors.hpp"
#include "artiplan/ros/trajectory.hpp"

namespace artiplan::ros {

struct RosExecutorOptions {
  BaxterTopics topics;
  VelocityLimits velocity_limits;  ///< per joint, for the trajectory times
};

class RosExecutor : public pipeline::Executor, public pipeline::LoopObserver {
 public:
  /// `arm_names` as in the scene ("left", "right"): they name the limbs' and grippers' action namespaces.
  RosExecutor(RosExecutorOptions options, const std::vector<std::string>& arm_names);
  ~RosExecutor() override;
  RosExecutor(const RosExecutor&) = delete;
  RosExecutor& operator=(const RosExecutor&) = delete;

  /// Throws RosError unless the robot reports itself enabled and every action server is up, within the timeout.
  void check_ready();
  /// The camera's calibration when a CameraInfo topic is configured.
  std::optional<CameraCalibration> camera_calibration();
  void execute(const articulated::DecodedStep& step, std::size_t step_number) override;
  cv::Mat capture() override;
  void on_plan(const pipeline::PlanRecord& plan) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace artiplan::ros
