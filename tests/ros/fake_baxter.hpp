#pragma once
// The tests' stand-in for Baxter with a world in it: the object on the table moves as the grippers move it. A
// gripper that closes over a link's midpoint grasps it; when it opens, the link (and the chain beyond it) has
// turned with the gripper's yaw (the simulated executor's physics, disturbances included). The camera shows the
// scene as the project's renderer draws it.

#include <memory>
#include <mutex>
#include <vector>

#include "artiplan/pipeline/executor.hpp"
#include "artiplan/pipeline/loop.hpp"
#include "support/baxter_stand_in.hpp"

namespace artiplan::ros::testing {

struct FakeBaxterOptions {
  StandInOptions ros;                               ///< which parts of the robot answer
  std::vector<pipeline::Disturbance> disturbances;  ///< after_step counts the rotations the grippers made
};

class FakeBaxter {
 public:
  FakeBaxter(const pipeline::LoopConfig& config, std::vector<double> initial_absolute_deg,
             FakeBaxterOptions options = {});
  [[nodiscard]] std::vector<RecordedGoal> goals() const { return stand_in_->goals(); }
  [[nodiscard]] std::vector<double> world() const;
  [[nodiscard]] std::size_t rotations() const;
  [[nodiscard]] std::size_t empty_grasps() const;  ///< closings over no link midpoint (not expected)

 private:
  struct Limb {
    robot::Arm arm;
    Eigen::VectorXd q;
    std::size_t grasped_link = 0;
    double grasp_yaw_deg = 0;
  };
  std::string on_trajectory(const std::string& arm, const JointTrajectory& trajectory);
  void on_gripper(const std::string& arm, bool closed);
  cv::Mat render();
  Limb& limb(const std::string& name);

  pipeline::LoopConfig config_;
  mutable std::mutex mutex_;
  pipeline::SimulatedExecutor world_;
  std::vector<Limb> limbs_;
  std::size_t rotations_ = 0, empty_grasps_ = 0, version_ = 0, rendered_version_ = static_cast<std::size_t>(-1);
  cv::Mat image_;
  std::unique_ptr<BaxterStandIn> stand_in_;  // last: its threads call into the members above
};

}  // namespace artiplan::ros::testing
