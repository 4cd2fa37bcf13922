#include "artiplan/planner.hpp"

#include <chrono>
#include <cmath>

#include "artiplan/pddl/parser.hpp"
#include "artiplan/task/grounder.hpp"

namespace artiplan {

std::string PlanStep::text() const {
  std::string line = "(" + action;
  for (const std::string& a : arguments) line += " " + a;
  return line + ")";
}

std::string Plan::to_ipc() const {
  std::string text;
  for (const PlanStep& step : steps) text += step.text() + "\n";
  text += "; cost = " + std::to_string(cost) + (action_costs ? " (general cost)" : " (unit cost)") + "\n";
  return text;
}

namespace {

Plan solve_parsed(const pddl::Domain& domain, const pddl::Problem& problem, const search::SearchOptions& options,
                  std::chrono::steady_clock::time_point start) {
  task::GroundingOptions grounding;
  if (std::isfinite(options.limits.time_seconds))  // grounding counts against the limit, and stops at it
    grounding.stop = [start, limit = options.limits.time_seconds] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >= limit;
    };
  task::Task task;
  try {
    task = task::ground(domain, problem, grounding);
  } catch (const task::TimeLimitError& e) {
    Plan plan;
    plan.status = search::Status::time_limit;
    plan.engine = options.engine;
    plan.message = e.what();
    plan.statistics.total_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    plan.statistics.search_seconds = 0;
    return plan;
  }
  search::SearchOptions remaining = options;
  const double used = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  remaining.limits.time_seconds = std::max(1e-3, options.limits.time_seconds - used);
  const search::SearchResult result = search::solve(task, remaining);
  Plan plan;
  plan.status = result.status;
  plan.cost = result.cost;
  plan.action_costs = task.has_action_costs();
  plan.statistics = result.statistics;
  plan.engine = result.engine;
  plan.message = result.message;
  for (task::OperatorId o : result.plan) {
    const task::OperatorView op = task.op(o);
    plan.steps.push_back({std::string(op.name), std::vector<std::string>(op.arguments.begin(), op.arguments.end())});
  }
  plan.statistics.total_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return plan;
}

}  // namespace

Plan plan_files(const std::string& domain_path, const std::string& problem_path, const search::SearchOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const pddl::Domain domain = pddl::load_domain(domain_path);
  const pddl::Problem problem = pddl::load_problem(problem_path, domain);
  return solve_parsed(domain, problem, options, start);
}

Plan plan_strings(std::string_view domain_text, std::string_view problem_text, const search::SearchOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const pddl::Domain domain = pddl::load_domain_string(domain_text);
  const pddl::Problem problem = pddl::load_problem_string(problem_text, domain);
  return solve_parsed(domain, problem, options, start);
}

}  // namespace artiplan
