#include "node_client.hpp"

#include <actionlib/client/simple_action_client.h>
#include <artiplan_msgs/ExecuteGoalAction.h>
#include <artiplan_msgs/Plan.h>
#include <ros/ros.h>

#include <chrono>
#include <mutex>
#include <thread>

namespace artiplan::ros::testing {

void set_parameter(const std::string& name, const std::string& value) {
  ::ros::param::set(name, value);
}
void set_parameter(const std::string& name, double value) {
  ::ros::param::set(name, value);
}
void set_parameter(const std::string& name, int value) {
  ::ros::param::set(name, value);
}

struct NodeClient::Impl {
  ::ros::NodeHandle handle;
  actionlib::SimpleActionClient<artiplan_msgs::ExecuteGoalAction> client;
  ::ros::Subscriber plans;
  std::mutex mutex;
  GoalRun run;

  explicit Impl(const std::string& node) : client(node + "/execute_goal", false) {
    plans = handle.subscribe<artiplan_msgs::Plan>(node + "/plan", 10, [this](const artiplan_msgs::PlanConstPtr& m) {
      PlanMessage plan;
      plan.replan = m->replan;
      plan.from_steps = m->from_steps;
      plan.actions = m->actions;
      plan.engine = m->engine;
      plan.optimal_length = m->optimal_length;
      std::lock_guard<std::mutex> lock(mutex);
      run.plans.push_back(plan);
    });
  }
};

NodeClient::NodeClient(const std::string& node) : impl_(std::make_unique<Impl>(node)) {}
NodeClient::~NodeClient() = default;

bool NodeClient::wait_for_server(double seconds) {
  return impl_->client.waitForServer(::ros::Duration(seconds));
}

GoalRun NodeClient::execute(const std::vector<double>& goal_deg, double deadline_s, bool cancel_after_first_step) {
  Impl& d = *impl_;
  {
    std::lock_guard<std::mutex> lock(d.mutex);
    d.run = {};
  }
  artiplan_msgs::ExecuteGoalGoal goal;
  goal.goal_deg = goal_deg;
  const auto start = std::chrono::steady_clock::now();
  d.client.sendGoal(goal, {}, {}, [&d](const artiplan_msgs::ExecuteGoalFeedbackConstPtr& feedback) {
    const artiplan_msgs::Step& m = feedback->step;
    StepMessage step;
    step.step = m.step;
    step.plan = m.plan;
    step.action = m.action;
    step.expected_steps = m.expected_steps;
    step.perceived_steps = m.perceived_steps;
    step.agrees = m.agrees;
    step.replanned = m.replanned;
    std::lock_guard<std::mutex> lock(d.mutex);
    d.run.feedback.push_back(step);
  });
  if (cancel_after_first_step) {
    const auto deadline = start + std::chrono::duration<double>(deadline_s);
    while (std::chrono::steady_clock::now() < deadline) {
      {
        std::lock_guard<std::mutex> lock(d.mutex);
        if (!d.run.feedback.empty()) break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    d.client.cancelGoal();
  }
  const bool answered = d.client.waitForResult(::ros::Duration(deadline_s));
  // The latched ~plan messages may trail the result by a moment.
  ::ros::Duration(0.2).sleep();
  std::lock_guard<std::mutex> lock(d.mutex);
  GoalRun run = d.run;
  run.answered = answered;
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.state = d.client.getState().toString();
  if (answered) {
    const auto result = d.client.getResult();
    run.result.goal_reached = result->goal_reached;
    run.result.code = result->code;
    run.result.message = result->message;
    run.result.replans = result->replans;
    run.result.executed_steps = result->executed_steps;
    run.result.final_steps = result->final_steps;
  } else {
    d.client.cancelGoal();
  }
  return run;
}

}  // namespace artiplan::ros::testing
