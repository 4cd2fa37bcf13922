#pragma once
// What a user of artiplan_node sees, through ROS messages only (C++17): the ~execute_goal action with its
// feedback, and the ~plan topic. Plus setting the node's parameters before it starts.

#include <memory>
#include <string>
#include <vector>

#include "artiplan/ros/node_interface.hpp"

namespace artiplan::ros::testing {

void set_parameter(const std::string& name, const std::string& value);
void set_parameter(const std::string& name, double value);
void set_parameter(const std::string& name, int value);

struct GoalRun {
  bool answered = false;  ///< a result came within the deadline
  std::string state;      ///< actionlib's final state ("SUCCEEDED", "ABORTED", ...)
  GoalOutcome result;
  std::vector<StepMessage> feedback;
  std::vector<PlanMessage> plans;  ///< seen on ~plan while the goal ran
  double seconds = 0;              ///< from sending the goal to its result
};

class NodeClient {
 public:
  /// `node` is the node's resolved name, e.g. "/artiplan_node".
  explicit NodeClient(const std::string& node);
  ~NodeClient();
  NodeClient(const NodeClient&) = delete;
  NodeClient& operator=(const NodeClient&) = delete;
  bool wait_for_server(double seconds);
  /// Sends the goal and waits for its result; with `cancel_after_first_step`, cancels it on the first feedback.
  GoalRun execute(const std::vector<double>& goal_deg, double deadline_s, bool cancel_after_first_step = false);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace artiplan::ros::testing
