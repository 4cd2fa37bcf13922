#pragma once
// artiplan_node: the planner between Baxter's head camera and its arms (docs/ros.md). It reads its parameters
// from the parameter server (~object, ~camera, ~scene, ~robot or /robot_description, ~domains, ~model,
// ~granularity, ~engine, ~time_limit, ~max_replans, ~timeout, topic names), offers the action
// ~execute_goal (artiplan_msgs/ExecuteGoal: feedback per executed step), and publishes ~plan, ~step and ~status.

namespace artiplan::ros {

/// Runs the node until it is shut down. Returns the process exit code: 0 after a normal shutdown, the outcome code
/// for bad parameters (Code::bad_input) or an unreachable master (Code::aborted), after a message on stderr.
int run_node(int argc, char** argv);

}  // namespace artiplan::ros
