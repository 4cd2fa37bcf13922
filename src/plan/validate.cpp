// validate(): a plan run through PlanExecutor from the initial state, then the goal.

#include <cmath>
#include <sstream>

#include "artiplan/plan/validator.hpp"

namespace artiplan::plan {

const char* to_string(Failure failure) {
  switch (failure) {
    case Failure::none: return "none";
    case Failure::invalid_task: return "invalid_task";
    case Failure::unsupported: return "unsupported";
    case Failure::unknown_action: return "unknown_action";
    case Failure::wrong_arity: return "wrong_arity";
    case Failure::unknown_object: return "unknown_object";
    case Failure::wrong_type: return "wrong_type";
    case Failure::precondition_false: return "precondition_false";
    case Failure::undefined_fluent: return "undefined_fluent";
    case Failure::goal_unmet: return "goal_unmet";
  }
  return "unknown";
}

namespace {

std::string number_text(double value) {
  if (std::isfinite(value) && value == std::floor(value) && std::fabs(value) < 1e15)
    return std::to_string(static_cast<long long>(value));
  std::ostringstream out;
  out.precision(12);
  out << value;
  return out.str();
}

}  // namespace

std::string ValidationResult::summary() const {
  if (valid) return "valid: " + std::to_string(length) + (length == 1 ? " step" : " steps") + ", cost " + number_text(cost);
  if (failure == Failure::invalid_task || failure == Failure::unsupported) return "cannot validate: " + reason;
  if (failed_step == 0) return "invalid: " + reason;
  return "invalid: step " + std::to_string(failed_step) + " " + failed_action + ": " + reason;
}

ValidationResult validate(const pddl::Domain& domain, const pddl::Problem& problem, const Plan& plan,
                          const ValidationOptions& options) {
  ValidationResult result;
  result.length = plan.size();
  PlanExecutor executor(domain, problem);
  if (!executor.ok()) {
    result.failure = executor.error_kind();
    result.reason = executor.error();
    return result;
  }
  result.has_metric = executor.has_metric();
  if (options.keep_trace) result.states.push_back(executor.state());
  for (std::size_t i = 0; i < plan.size(); ++i) {
    PlanExecutor::StepOutcome outcome = executor.apply(plan[i]);
    if (!outcome.applied()) {
      result.failure = outcome.failure;
      result.failed_step = i + 1;
      result.failed_action = plan[i].str();
      result.failed_location = plan[i].location;
      result.failed_condition = std::move(outcome.failed_condition);
      result.reason = std::move(outcome.reason);
      result.cost = executor.cost();
      return result;
    }
    ++result.steps_applied;
    if (options.keep_trace) result.states.push_back(executor.state());
  }
  result.cost = executor.cost();
  std::string binding;
  if (!executor.goal_holds(&result.failed_condition, &binding)) {
    result.failure = Failure::goal_unmet;
    result.reason = "goal " + result.failed_condition + " is not satisfied at the end of the plan" +
                    (binding.empty() ? "" : " (for " + binding + ")");
    return result;
  }
  result.valid = true;
  return result;
}

}  // namespace artiplan::plan
