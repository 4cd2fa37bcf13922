#include "artiplan/ros/executor.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace artiplan::ros {

namespace {
bool same_rotation(const articulated::Rotation& a, const articulated::Rotation& b) {
  return a.joint == b.joint && a.direction == b.direction && std::abs(a.angle_deg - b.angle_deg) < 1e-9;
}
}  // namespace

struct RosExecutor::Impl {
  struct Limb {
    std::string name;
    std::optional<Eigen::VectorXd> commanded;  ///< the last position sent: where the next trajectory starts
    std::optional<bool> gripper_closed;
  };

  RosExecutorOptions options;
  BaxterClient client;
  std::vector<Limb> limbs;
  const pipeline::PlanRecord* plan = nullptr;
  std::size_t next_step = 0;

  Impl(RosExecutorOptions o, const std::vector<std::string>& arms)
      : options(std::move(o)), client(options.topics, arms) {
    for (const std::string& arm : arms) limbs.push_back({arm, std::nullopt, std::nullopt});
  }

  Limb& limb(const std::string& name) {
    for (Limb& l : limbs)
      if (l.name == name) return l;
    throw std::invalid_argument("no limb '" + name + "' (the scene's arms name the limbs)");
  }

  void move(Limb& l, const std::vector<std::string>& joints, const std::vector<Eigen::VectorXd>& through) {
    if (through.empty()) return;
    JointTrajectory trajectory;
    trajectory.joint_names = joints;
    for (const TimedWaypoint& w :
         time_waypoints(joints, l.commanded.value_or(through.front()), through, options.velocity_limits)) {
      trajectory.positions.emplace_back(w.q.data(), w.q.data() + w.q.size());
      trajectory.times_s.push_back(w.time_from_start_s);
    }
    client.follow(l.name, trajectory);
    l.commanded = through.back();
  }

  void grip(Limb& l, bool closed) {
    if (l.gripper_closed == closed) return;
    client.grip(l.name, closed);
    l.gripper_closed = closed;
  }
};

RosExecutor::RosExecutor(RosExecutorOptions options, const std::vector<std::string>& arm_names)
    : impl_(std::make_unique<Impl>(std::move(options), arm_names)) {}

RosExecutor::~RosExecutor() = default;

void RosExecutor::check_ready() {
  impl_->client.check_ready();
}

std::optional<CameraCalibration> RosExecutor::camera_calibration() {
  return impl_->client.camera_calibration();
}

void RosExecutor::on_plan(const pipeline::PlanRecord& plan) {
  Impl& d = *impl_;
  d.plan = &plan;
  d.next_step = 0;
  for (std::size_t a = 0; a < plan.targets.arm_names.size(); ++a) {
    Impl::Limb& l = d.limb(plan.targets.arm_names[a]);
    if (!l.commanded) l.commanded = plan.targets.start[a];
  }
}

void RosExecutor::execute(const articulated::DecodedStep& step, std::size_t /*step_number*/) {
  Impl& d = *impl_;
  if (d.plan == nullptr || d.next_step >= d.plan->targets.steps.size())
    throw std::logic_error("RosExecutor::execute: a step without joint targets (on_plan not called?)");
  const robot::StepTargets& targets = d.plan->targets.steps[d.next_step++];
  if (!same_rotation(targets.rotation, step.rotation))
    throw std::logic_error("RosExecutor::execute: the step does not match its joint targets");
  const auto joints_of = [&](const std::string& arm) -> const std::vector<std::string>& {
    const std::vector<std::string>& names = d.plan->targets.arm_names;
    return d.plan->targets.joint_names.at(
        static_cast<std::size_t>(std::find(names.begin(), names.end(), arm) - names.begin()));
  };

  // The still side first: the holding arm takes its pose and closes (for j1 it only stands clear).
  Impl::Limb& holder = d.limb(targets.holding.arm);
  d.grip(holder, false);
  d.move(holder, joints_of(holder.name), {targets.holding.q});
  if (targets.holding.holds) d.grip(holder, true);

  // The moving side: one trajectory up to each waypoint where the gripper changes state, then the change (it
  // reaches the grasp open and closes there; it reaches the release closed and opens there).
  Impl::Limb& mover = d.limb(targets.rotating.arm);
  const std::vector<std::string>& joints = joints_of(mover.name);
  d.grip(mover, false);
  std::vector<Eigen::VectorXd> stretch;
  for (const robot::Waypoint& w : targets.rotating.waypoints) {
    stretch.push_back(w.q);
    if (w.gripper_closed != mover.gripper_closed.value_or(false)) {
      d.move(mover, joints, stretch);
      stretch.clear();
      d.grip(mover, w.gripper_closed);
    }
  }
  d.move(mover, joints, stretch);
  d.grip(mover, false);
  d.grip(holder, false);
}

cv::Mat RosExecutor::capture() {
  return impl_->client.next_image();
}

}  // namespace artiplan::ros
