#include "fake_baxter.hpp"

#include <cmath>

#include "artiplan/robot/targets.hpp"

namespace artiplan::ros::testing {

namespace {
double wrapped_deg(double angle) {
  while (angle > 180) angle -= 360;
  while (angle <= -180) angle += 360;
  return angle;
}
pipeline::SimulatorOptions simulator(const FakeBaxterOptions& options) {
  pipeline::SimulatorOptions s;
  s.disturbances = options.disturbances;
  return s;
}
}  // namespace

FakeBaxter::FakeBaxter(const pipeline::LoopConfig& config, std::vector<double> initial_absolute_deg,
                       FakeBaxterOptions options)
    : config_(config), world_(config.object, config.camera, std::move(initial_absolute_deg), simulator(options)) {
  StandInOptions ros = options.ros;
  ros.arms.clear();
  for (const robot::Arm& arm : config.arms) {
    limbs_.push_back({arm, arm.start, 0, 0});
    ros.arms.push_back(arm.name);
  }
  StandInHooks hooks;
  hooks.on_trajectory = [this](const std::string& arm, const JointTrajectory& t) { return on_trajectory(arm, t); };
  hooks.on_gripper = [this](const std::string& arm, bool closed) { on_gripper(arm, closed); };
  hooks.render = [this] { return render(); };
  stand_in_ = std::make_unique<BaxterStandIn>(ros, hooks);
}

FakeBaxter::Limb& FakeBaxter::limb(const std::string& name) {
  for (Limb& l : limbs_)
    if (l.arm.name == name) return l;
  throw std::logic_error("no limb " + name);
}

std::string FakeBaxter::on_trajectory(const std::string& arm, const JointTrajectory& trajectory) {
  std::lock_guard<std::mutex> lock(mutex_);
  Limb& l = limb(arm);
  if (trajectory.joint_names != l.arm.chain.joint_names() || trajectory.positions.empty())
    return "the joints are not those of the " + arm + " limb";
  const std::vector<double>& last = trajectory.positions.back();
  l.q = Eigen::Map<const Eigen::VectorXd>(last.data(), static_cast<Eigen::Index>(last.size()));
  return "";
}

void FakeBaxter::on_gripper(const std::string& arm, bool closed) {
  std::lock_guard<std::mutex> lock(mutex_);
  Limb& l = limb(arm);
  const robot::GripperPose pose = robot::gripper_pose(l.arm.chain, l.q);
  if (closed) {
    const std::vector<double>& absolute = world_.world();
    l.grasped_link = 0;
    for (std::size_t link = 1; link <= absolute.size(); ++link) {
      const robot::LinkGrasp at = robot::link_grasp(config_.scene, config_.object.object, absolute, link);
      if ((at.position - pose.position).norm() < 0.02) l.grasped_link = link;
    }
    if (l.grasped_link == 0) ++empty_grasps_;
    l.grasp_yaw_deg = pose.yaw_deg;
  } else if (l.grasped_link != 0) {
    const double turned = wrapped_deg(pose.yaw_deg - l.grasp_yaw_deg);
    if (std::abs(turned) > 1e-3) {
      articulated::DecodedStep step;
      step.rotation = {l.grasped_link, turned >= 0 ? +1 : -1, std::abs(turned)};
      world_.execute(step, ++rotations_);
      ++version_;
    }
    l.grasped_link = 0;
  }
}

cv::Mat FakeBaxter::render() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (rendered_version_ != version_) {
    image_ = world_.capture();
    rendered_version_ = version_;
  }
  return image_;
}

std::vector<double> FakeBaxter::world() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return world_.world();
}
std::size_t FakeBaxter::rotations() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return rotations_;
}
std::size_t FakeBaxter::empty_grasps() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return empty_grasps_;
}

}  // namespace artiplan::ros::testing
