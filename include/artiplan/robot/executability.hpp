#pragma once
// Whether the arms can work on the object in a given configuration: for every joint j_i, some arm assignment
// grasps l_{i-1} (the holder; nothing for j1) and l_i (the rotator) from above — reachable by IK, and free of
// collisions with the table, the robot's body, the object and each other, fingers closed on their links. Meant as
// the `accept(configuration)` callback of pipeline::configuration_pruner: the planner then only goes through
// configurations in which every rotation can start. IK results are cached per arm and link pose, verdicts per
// configuration. This is a necessary condition, not a proof: the arc of a rotation and the transits are checked
// afterwards by plan_motions.

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <tuple>
#include <vector>

#include "artiplan/robot/collision.hpp"
#include "artiplan/robot/targets.hpp"

namespace artiplan::robot {

struct ExecutabilityOptions {
  /// every_joint: every joint j_i has an assignment with both grasps (l_{i-1}, l_i) reachable and free of
  /// collisions together (the arms against each other too). every_link: every link can be grasped by some arm
  /// alone, free of collisions with the table, the body and the object (the other arm at its start) — weaker,
  /// prunes fewer configurations, leaves conflicts between the arms to plan_motions.
  enum class Mode { every_joint, every_link };
  Mode mode = Mode::every_joint;
  IkOptions ik = [] {
    IkOptions options;
    options.restarts = 12;  // a reachable top-down grasp is found in the first few; more only slows refusals
    options.classify_failure = false;
    return options;
  }();
  CollisionOptions collision;
};

struct ExecutabilityStatistics {
  std::uint64_t configurations = 0;  ///< calls
  std::uint64_t cached = 0;          ///< calls answered from the configuration cache
  std::uint64_t ik_solves = 0;       ///< grasp poses solved (the rest came from the pose cache)
  std::uint64_t rejected = 0;
};

class ExecutabilityTest {
 public:
  ExecutabilityTest(std::vector<Arm> arms, Scene scene, const CollisionGeometry& geometry,
                    articulated::ArticulatedObject object, ExecutabilityOptions options = {});
  /// Whether every joint of the object, in absolute orientations `absolute_deg`, could be turned.
  bool operator()(const std::vector<double>& absolute_deg);
  /// The first joint that no assignment can turn in this configuration (1-based; in every_link mode the first link
  /// no arm can grasp), or nothing.
  std::optional<std::size_t> blocked_joint(const std::vector<double>& absolute_deg);
  /// Accepts this configuration from now on, whatever the arms can do there: the configuration the object is in
  /// (a plan has to start from it, and the first rotation is checked by plan_motions).
  void accept_always(const std::vector<double>& absolute_deg);
  [[nodiscard]] const ExecutabilityStatistics& statistics() const { return statistics_; }

 private:
  using PoseKey = std::tuple<std::size_t, long, long, long>;  // arm, x mm, y mm, yaw in tenths of a degree mod 180
  std::optional<Eigen::VectorXd> grasp(std::size_t arm, const LinkGrasp& pose);
  static std::vector<long> key_of(const std::vector<double>& absolute_deg);

  std::vector<Arm> arms_;
  Scene scene_;
  articulated::ArticulatedObject object_;
  ExecutabilityOptions options_;
  std::unique_ptr<CollisionChecker> checker_;
  std::map<PoseKey, std::optional<Eigen::VectorXd>> poses_;
  std::map<std::vector<long>, std::optional<std::size_t>> configurations_;
  ExecutabilityStatistics statistics_;
};

}  // namespace artiplan::robot
