#pragma once
// The node's own ROS face in plain types: its parameters, the ~execute_goal action (artiplan_msgs/ExecuteGoal),
// and the ~plan, ~step and ~status topics. (C++17, like baxter_client.hpp.)

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace artiplan::ros {

/// ros::init with the node's name and the command line's remappings.
void init_node(int argc, char** argv, const std::string& name);
/// Whether a master answers at the master URI (a single, short attempt).
bool master_reachable();
std::string master_uri();
/// Spins the callbacks on `threads` threads until the node is shut down (SIGINT, rosnode kill).
void spin_until_shutdown(int threads);

/// The node's private parameters (~name). Getters return std::nullopt when the parameter is not set and throw
/// std::invalid_argument when it has another type.
class NodeParameters {
 public:
  NodeParameters();
  [[nodiscard]] std::optional<std::string> text(const std::string& name) const;
  [[nodiscard]] std::optional<double> number(const std::string& name) const;
  [[nodiscard]] std::optional<int> integer(const std::string& name) const;
  [[nodiscard]] std::optional<bool> flag(const std::string& name) const;
  /// A global parameter (e.g. "/robot_description").
  [[nodiscard]] std::optional<std::string> global_text(const std::string& name) const;
  /// The fully resolved name of ~name, for messages.
  [[nodiscard]] std::string resolve(const std::string& name) const;
};

struct PlanMessage {
  unsigned replan = 0;
  std::vector<int> from_steps;
  std::vector<std::string> actions;
  std::string engine;
  unsigned optimal_length = 0;
};

struct StepMessage {
  unsigned step = 0, plan = 0;
  std::string action;
  std::vector<int> expected_steps, perceived_steps;
  bool agrees = true, replanned = false;
};

struct GoalOutcome {
  bool goal_reached = false;
  int code = 0;
  std::string message;
  unsigned replans = 0, executed_steps = 0;
  std::vector<int> final_steps;
};

class NodeInterface {
 public:
  /// `run` carries out one goal (absolute orientations in degrees) on the action server's thread.
  explicit NodeInterface(std::function<GoalOutcome(const std::vector<double>& goal_deg)> run);
  ~NodeInterface();
  NodeInterface(const NodeInterface&) = delete;
  NodeInterface& operator=(const NodeInterface&) = delete;

  void publish_plan(const PlanMessage& plan);
  /// On ~step and as feedback of the active goal.
  void publish_step(const StepMessage& step);
  void publish_status(const std::string& state, const std::string& message, int code);
  [[nodiscard]] std::string action_name() const;
  /// Whether the client has cancelled the active goal (run then ends it early; the result is PREEMPTED).
  [[nodiscard]] bool cancel_requested() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace artiplan::ros
