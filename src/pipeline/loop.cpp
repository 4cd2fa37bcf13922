#include "artiplan/pipeline/loop.hpp"

#include <cmath>
#include <filesystem>

#include "artiplan/articulated/encoding.hpp"
#include "artiplan/pddl/parser.hpp"
#include "artiplan/perception/problem.hpp"
#include "artiplan/pipeline/collision.hpp"
#include "artiplan/plan/plan_file.hpp"
#include "artiplan/plan/validator.hpp"
#include "artiplan/task/grounder.hpp"

namespace artiplan::pipeline {

std::vector<int> to_steps(const std::vector<double>& absolute_deg, int granularity_deg) {
  const int count = 360 / granularity_deg;
  std::vector<int> steps;
  steps.reserve(absolute_deg.size());
  for (double angle : absolute_deg) {
    const int k = static_cast<int>(std::lround(angle / granularity_deg));
    steps.push_back(((k % count) + count) % count);
  }
  return steps;
}

namespace {

// Everything needed to plan from a configuration, made once per run.
class Planner {
 public:
  Planner(const LoopConfig& config) : config_(config) {
    const articulated::Model model = config.perception.model;
    domain_path_ = (std::filesystem::path(config.domains_directory) / articulated::domain_path(model)).string();
    try {
      domain_ = pddl::load_domain(domain_path_);
    } catch (const pddl::PddlError& e) {
      throw LoopError(LoopError::Kind::bad_input, "the domain " + domain_path_ + " has errors:\n" +
                                                      e.diagnostics().format());
    }
  }

  PlanRecord plan(const perception::Perception& perceived, std::size_t replan) const {
    PlanRecord record;
    record.replan = replan;
    record.from_steps = perceived.configuration_steps;
    record.problem_pddl = perception::perceived_problem(perceived, config_.goal_steps,
                                                        replan == 0 ? "perceived" : "replan-" + std::to_string(replan));
    const pddl::Problem problem = pddl::load_problem_string(record.problem_pddl, domain_, "<perceived problem>");
    const task::Task task = task::ground(domain_, problem);
    search::SearchOptions options = config_.search;
    if (config_.collision_free || config_.workspace.bounded()) {
      // The object lies on the table: configurations where it would lie on itself are not states of the world,
      // and those that leave the workspace could be neither seen nor reached.
      const articulated::ArticulatedObject object = config_.object.object;
      const double clearance = config_.collision_free ? config_.link_clearance_m : -1;
      const LoopConfig::Workspace workspace = config_.workspace;
      options.pruner = configuration_pruner(
          task, config_.perception.model, object.num_links(),
          [object, clearance, workspace](const std::vector<double>& absolute) {
            if (clearance >= 0 && self_colliding(object, absolute, clearance)) return false;
            if (!workspace.bounded()) return true;
            for (const articulated::Point2& p : articulated::chain_points(object, absolute))
              if (!workspace.contains(p.x, p.y)) return false;
            return true;
          });
    }
    const search::SearchResult result = search::solve(task, options);
    record.engine = result.engine;
    record.statistics = result.statistics;
    if (result.status != search::Status::solved)
      throw LoopError(LoopError::Kind::no_plan,
                      std::string("no plan from the perceived configuration: ") + search::to_string(result.status) +
                          (result.message.empty() ? "" : " (" + result.message + ")"),
                      result.status);

    plan::Plan steps;
    std::vector<articulated::ActionCall> calls;
    for (task::OperatorId id : result.plan) {
      const task::OperatorView op = task.op(id);
      plan::PlanStep step;
      step.action = std::string(op.name);
      step.arguments.assign(op.arguments.begin(), op.arguments.end());
      calls.push_back({step.action, step.arguments});
      steps.push_back(std::move(step));
    }
    record.plan_ipc = plan::write_plan(steps);

    // The independent witness: a plan the lifted validator rejects is never executed.
    const plan::ValidationResult validation = plan::validate(domain_, problem, steps);
    if (!validation.valid)
      throw LoopError(LoopError::Kind::invalid_plan, "the planner's plan failed validation: " + validation.summary());

    const articulated::DecodedProblem decoded = articulated::decode_problem(domain_, problem);
    record.steps = articulated::decode_plan(decoded, calls);
    record.optimal_length =
        articulated::optimal_plan_length(decoded.initial_absolute, decoded.goal_absolute, decoded.granularity_deg);
    record.targets = robot::plan_targets(config_.arms, config_.scene, config_.object.object, decoded.initial_absolute,
                                         record.steps, config_.targets);
    if (!record.targets.feasible()) {
      std::string message = "the plan cannot be carried out by the arms:";
      for (const robot::InfeasibleStep& s : record.targets.infeasible) message += "\n  " + s.describe();
      throw LoopError(LoopError::Kind::unreachable, message);
    }
    return record;
  }

 private:
  const LoopConfig& config_;
  std::string domain_path_;
  pddl::Domain domain_;
};

}  // namespace

LoopResult run_loop(const LoopConfig& config, Executor& executor, LoopObserver* observer) {
  const int delta = config.perception.granularity_deg;
  if (delta <= 0 || 360 % delta != 0)
    throw LoopError(LoopError::Kind::bad_input, "the granularity must divide 360, not " + std::to_string(delta));
  if (config.goal_steps.size() != config.object.object.num_links())
    throw LoopError(LoopError::Kind::bad_input, "the goal gives " + std::to_string(config.goal_steps.size()) +
                                                    " orientations for an object of " +
                                                    std::to_string(config.object.object.num_links()) + " links");
  const Planner planner(config);
  LoopResult result;

  auto look = [&](std::size_t after_step) {
    perception::Perception seen = perception::perceive(executor.capture(), config.object, config.camera, config.perception);
    if (observer != nullptr) observer->on_perceived(seen, after_step);
    return seen;
  };

  perception::Perception seen = look(0);
  result.initial_steps = seen.configuration_steps;
  std::size_t executed = 0;
  while (true) {
    if (seen.configuration_steps == config.goal_steps) {
      result.goal_reached = true;
      break;
    }
    if (result.plans.size() > config.max_replans) {
      result.reason = "the scene still disagreed with the plan after " + std::to_string(config.max_replans) +
                      " replans; giving up";
      break;
    }
    result.plans.push_back(planner.plan(seen, result.plans.size()));
    const PlanRecord& record = result.plans.back();
    if (observer != nullptr) observer->on_plan(record);

    bool replan = false;
    for (const articulated::DecodedStep& step : record.steps) {
      if (executed >= config.max_steps) break;
      executor.execute(step, ++executed);
      seen = look(executed);
      LogEntry entry;
      entry.step = executed;
      entry.plan = result.plans.size() - 1;
      entry.action = "(" + step.action.name;
      for (const std::string& a : step.action.arguments) entry.action += " " + a;
      entry.action += ")";
      entry.expected_steps = to_steps(step.absolute_after, delta);
      entry.perceived_steps = seen.configuration_steps;
      entry.agrees = entry.expected_steps == entry.perceived_steps;
      entry.replanned = !entry.agrees;
      result.log.push_back(entry);
      if (observer != nullptr) observer->on_step(entry);
      if (!entry.agrees) {
        replan = true;
        break;
      }
    }
    if (executed >= config.max_steps && !replan) {
      result.reason = "stopped after " + std::to_string(executed) + " executed steps without seeing the goal";
      break;
    }
    if (replan) ++result.replans;
    // Without a mismatch the plan ran to its end: the goal check at the top decides (a final image that shows
    // something else than the goal leads to a replan from it).
    if (!replan && seen.configuration_steps != config.goal_steps) ++result.replans;
  }
  result.final_steps = seen.configuration_steps;
  return result;
}

}  // namespace artiplan::pipeline
