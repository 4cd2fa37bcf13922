#include "artiplan/ros/node_interface.hpp"

#include <actionlib/server/simple_action_server.h>
#include <artiplan_msgs/ExecuteGoalAction.h>
#include <artiplan_msgs/Plan.h>
#include <artiplan_msgs/Status.h>
#include <artiplan_msgs/Step.h>
#include <ros/ros.h>

#include <stdexcept>

namespace artiplan::ros {

void init_node(int argc, char** argv, const std::string& name) {
  ::ros::init(argc, argv, name);
}

bool master_reachable() {
  return ::ros::master::check();
}

std::string master_uri() {
  return ::ros::master::getURI();
}

void spin_until_shutdown(int threads) {
  ::ros::AsyncSpinner spinner(static_cast<std::uint32_t>(threads));
  spinner.start();
  ::ros::waitForShutdown();
}

namespace {
template <typename T>
std::optional<T> get(const std::string& resolved) {
  XmlRpc::XmlRpcValue value;
  if (!::ros::param::get(resolved, value)) return std::nullopt;
  T typed{};
  if (!::ros::param::get(resolved, typed))
    throw std::invalid_argument("the parameter " + resolved + " has the wrong type");
  return typed;
}
}  // namespace

NodeParameters::NodeParameters() = default;
std::string NodeParameters::resolve(const std::string& name) const {
  return ::ros::names::resolve("~" + name);
}
std::optional<std::string> NodeParameters::text(const std::string& name) const {
  return get<std::string>(resolve(name));
}
std::optional<double> NodeParameters::number(const std::string& name) const {
  return get<double>(resolve(name));
}
std::optional<int> NodeParameters::integer(const std::string& name) const {
  return get<int>(resolve(name));
}
std::optional<bool> NodeParameters::flag(const std::string& name) const {
  return get<bool>(resolve(name));
}
std::optional<std::string> NodeParameters::global_text(const std::string& name) const {
  return get<std::string>(name);
}

struct NodeInterface::Impl {
  using Server = actionlib::SimpleActionServer<artiplan_msgs::ExecuteGoalAction>;
  ::ros::NodeHandle handle{"~"};
  ::ros::Publisher plan_publisher = handle.advertise<artiplan_msgs::Plan>("plan", 10, true);
  ::ros::Publisher step_publisher = handle.advertise<artiplan_msgs::Step>("step", 10, true);
  ::ros::Publisher status_publisher = handle.advertise<artiplan_msgs::Status>("status", 10, true);
  std::function<GoalOutcome(const std::vector<double>&)> run;
  Server server;

  explicit Impl(std::function<GoalOutcome(const std::vector<double>&)> r)
      : run(std::move(r)),
        server(
            handle, "execute_goal", [this](const auto& goal) { execute(goal); }, false) {}

  void execute(const artiplan_msgs::ExecuteGoalGoalConstPtr& goal) {
    const GoalOutcome outcome = run(goal->goal_deg);
    artiplan_msgs::ExecuteGoalResult result;
    result.goal_reached = outcome.goal_reached;
    result.code = outcome.code;
    result.message = outcome.message;
    result.replans = outcome.replans;
    result.executed_steps = outcome.executed_steps;
    result.final_steps = outcome.final_steps;
    if (outcome.goal_reached)
      server.setSucceeded(result, outcome.message);
    else if (server.isPreemptRequested())
      server.setPreempted(result, outcome.message);
    else
      server.setAborted(result, outcome.message);
  }
};

NodeInterface::NodeInterface(std::function<GoalOutcome(const std::vector<double>& goal_deg)> run)
    : impl_(std::make_unique<Impl>(std::move(run))) {
  impl_->server.start();
}

NodeInterface::~NodeInterface() {
  impl_->server.shutdown();
}

void NodeInterface::publish_plan(const PlanMessage& plan) {
  artiplan_msgs::Plan message;
  message.replan = plan.replan;
  message.from_steps = plan.from_steps;
  message.actions = plan.actions;
  message.engine = plan.engine;
  message.optimal_length = plan.optimal_length;
  impl_->plan_publisher.publish(message);
}

void NodeInterface::publish_step(const StepMessage& step) {
  artiplan_msgs::Step message;
  message.step = step.step;
  message.plan = step.plan;
  message.action = step.action;
  message.expected_steps = step.expected_steps;
  message.perceived_steps = step.perceived_steps;
  message.agrees = step.agrees;
  message.replanned = step.replanned;
  impl_->step_publisher.publish(message);
  artiplan_msgs::ExecuteGoalFeedback feedback;
  feedback.step = message;
  if (impl_->server.isActive()) impl_->server.publishFeedback(feedback);
}

void NodeInterface::publish_status(const std::string& state, const std::string& message, int code) {
  artiplan_msgs::Status status;
  status.state = state;
  status.message = message;
  status.code = code;
  impl_->status_publisher.publish(status);
}

bool NodeInterface::cancel_requested() const {
  return impl_->server.isPreemptRequested();
}

std::string NodeInterface::action_name() const {
  return impl_->handle.resolveName("execute_goal");
}

}  // namespace artiplan::ros
