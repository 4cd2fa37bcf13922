// Building the scene's arms from a robot model.
#include <algorithm>

#include "artiplan/robot/targets.hpp"

namespace artiplan::robot {

std::vector<Arm> make_arms(const RobotModel& model, const Scene& scene) {
  std::vector<Arm> arms;
  for (const ArmSpec& spec : scene.arms) {
    Arm arm;
    arm.name = spec.name;
    arm.jaw_closed = spec.jaw_closed;
    arm.jaw_open = spec.jaw_open;
    try {
      arm.chain = model.chain(spec.base_link, spec.tip_link);
    } catch (const RobotModelError& error) {
      // Name the arm: with another robot's URDF the culprit is often the scene's (default, Baxter) arms.
      throw RobotModelError(std::string(error.what()) + " (arm '" + spec.name + "' of the scene: " + spec.base_link +
                            " to " + spec.tip_link + ")");
    }
    arm.start = arm.chain.clamped(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(arm.chain.dof())));
    const std::vector<std::string> names = arm.chain.joint_names();
    const auto set_joints = [&](const char* what, const std::vector<std::pair<std::string, double>>& values,
                                Eigen::VectorXd& q) {
      for (const auto& [joint, value] : values) {
        const auto found = std::find(names.begin(), names.end(), joint);
        if (found == names.end())
          throw SceneError("arm '" + spec.name + "': " + what + ": joint '" + joint + "' is not on the chain from '" +
                           spec.base_link + "' to '" + spec.tip_link + "'");
        const auto index = static_cast<std::size_t>(found - names.begin());
        const ChainJoint& limits = arm.chain.joints[index];
        if (limits.limited() && (value < limits.lower - 1e-9 || value > limits.upper + 1e-9))
          throw SceneError("arm '" + spec.name + "': " + what + ": " + joint + " = " + std::to_string(value) +
                           " is outside its limits [" + std::to_string(limits.lower) + ", " +
                           std::to_string(limits.upper) + "]");
        q[static_cast<Eigen::Index>(index)] = value;
      }
    };
    set_joints("start", spec.start, arm.start);
    arm.park = arm.start;  // joints the park pose does not name stay where the start has them
    set_joints("park", spec.park, arm.park);
    arms.push_back(std::move(arm));
  }
  return arms;
}

}  // namespace artiplan::robot
