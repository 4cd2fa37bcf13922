// Can every joint be turned in this configuration? IK per grasp pose (cached), FCL per assignment.
#include "artiplan/robot/executability.hpp"

#include <cmath>

namespace artiplan::robot {

ExecutabilityTest::ExecutabilityTest(std::vector<Arm> arms, Scene scene, const CollisionGeometry& geometry,
                                     articulated::ArticulatedObject object, ExecutabilityOptions options)
    : arms_(std::move(arms)),
      scene_(std::move(scene)),
      object_(std::move(object)),
      options_(options),
      checker_(std::make_unique<CollisionChecker>(geometry, arms_, scene_, object_, options.collision)) {}

std::optional<Eigen::VectorXd> ExecutabilityTest::grasp(std::size_t arm, const LinkGrasp& pose) {
  const double yaw = std::fmod(std::fmod(pose.heading_deg, 180.0) + 180.0, 180.0);  // a parallel gripper: mod 180
  const PoseKey key{arm, std::lround(pose.position.x() * 1000), std::lround(pose.position.y() * 1000),
                    std::lround(yaw * 10) % 1800};
  if (const auto found = poses_.find(key); found != poses_.end()) return found->second;
  ++statistics_.ik_solves;
  std::optional<Eigen::VectorXd> solution;
  for (const double flip : {0.0, 180.0}) {
    const IkResult result =
        solve_ik(arms_[arm].chain, top_down_pose(pose.position, yaw + flip), arms_[arm].start, options_.ik);
    if (result.ok()) {
      solution = result.q;
      break;
    }
  }
  poses_.emplace(key, solution);
  return solution;
}

std::optional<std::size_t> ExecutabilityTest::blocked_joint(const std::vector<double>& absolute_deg) {
  ++statistics_.configurations;
  std::vector<long> key = key_of(absolute_deg);
  if (const auto found = configurations_.find(key); found != configurations_.end()) {
    ++statistics_.cached;
    return found->second;
  }
  std::optional<std::size_t> blocked;
  if (options_.mode == ExecutabilityOptions::Mode::every_link) {
    for (std::size_t link = 1; link <= object_.num_links() && !blocked; ++link) {
      bool possible = false;
      for (std::size_t arm = 0; arm < 2 && !possible; ++arm) {
        const std::optional<Eigen::VectorXd> q = grasp(arm, link_grasp(scene_, object_, absolute_deg, link));
        if (!q) continue;
        WorldState world;
        world.absolute_deg = absolute_deg;
        world.arms.resize(2);
        world.arms[arm] = {*q, true, link};
        world.arms[1 - arm] = {arms_[1 - arm].start, false, 0};
        possible = !checker_->check(world);
      }
      if (!possible) blocked = link;
    }
    if (blocked) ++statistics_.rejected;
    configurations_.emplace(std::move(key), blocked);
    return blocked;
  }
  for (std::size_t joint = 1; joint <= object_.num_links() && !blocked; ++joint) {
    // The grasp points as a rotation from here would place them (held off the midpoints if they are too close).
    double along_held = 0.5, along_turned = 0.5;
    if (joint >= 2) {
      const std::optional<GraspSpacing> spacing =
          space_grasps(scene_, object_, absolute_deg, articulated::Rotation{joint, 1, 0.0});
      if (!spacing) {
        blocked = joint;
        break;
      }
      along_held = spacing->holder_along;
      along_turned = spacing->rotator_along;
    }
    bool possible = false;
    for (std::size_t holder = 0; holder < 2 && !possible; ++holder) {
      const std::size_t rotator = 1 - holder;
      const std::optional<Eigen::VectorXd> turn =
          grasp(rotator, link_grasp(scene_, object_, absolute_deg, joint, along_turned));
      if (!turn) continue;
      WorldState world;
      world.absolute_deg = absolute_deg;
      world.arms.resize(2);
      world.arms[rotator] = {*turn, true, joint};
      if (joint >= 2) {
        const std::optional<Eigen::VectorXd> hold =
            grasp(holder, link_grasp(scene_, object_, absolute_deg, joint - 1, along_held));
        if (!hold) continue;
        world.arms[holder] = {*hold, true, joint - 1};
      } else {
        world.arms[holder] = {arms_[holder].start, false, 0};  // j1: the other arm stays out of the way
      }
      possible = !checker_->check(world);
    }
    if (!possible) blocked = joint;
  }
  if (blocked) ++statistics_.rejected;
  configurations_.emplace(std::move(key), blocked);
  return blocked;
}

std::vector<long> ExecutabilityTest::key_of(const std::vector<double>& absolute_deg) {
  std::vector<long> key;
  for (double angle : absolute_deg) key.push_back(std::lround(articulated::normalize_degrees(angle) * 10));
  return key;
}

void ExecutabilityTest::accept_always(const std::vector<double>& absolute_deg) {
  configurations_[key_of(absolute_deg)] = std::nullopt;
}

bool ExecutabilityTest::operator()(const std::vector<double>& absolute_deg) {
  return !blocked_joint(absolute_deg);
}

}  // namespace artiplan::robot
