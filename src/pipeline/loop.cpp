#include "artiplan/pipeline/loop.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>

#include "artiplan/articulated/codec.hpp"
#include "artiplan/pddl/parser.hpp"
#include "artiplan/pddl/writer.hpp"
#include "artiplan/pipeline/arm_pruner.hpp"
#include "artiplan/pipeline/collision.hpp"
#include "artiplan/plan/plan_file.hpp"
#include "artiplan/planner.hpp"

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

// Plans from perceived configurations: one planner object per run, grounded once; every replan starts the same
// task from the facts of the new configuration.
class LoopPlanner {
 public:
  explicit LoopPlanner(const LoopConfig& config)
      : config_(config),
        codec_(config.perception.model, config.object.object.num_links(), config.perception.granularity_deg) {
    domain_path_ =
        (std::filesystem::path(config.domains_directory) / articulated::domain_path(codec_.model())).string();
    pddl::Diagnostics diagnostics;
    std::optional<pddl::Domain> domain = pddl::parse_domain_file(domain_path_, diagnostics);
    if (!domain)
      throw LoopError(LoopError::Kind::bad_input,
                      "the domain " + domain_path_ + " has errors:\n" + diagnostics.format());
    domain_ = std::move(*domain);
  }

  PlanRecord plan(const perception::Perception& perceived, std::size_t replan) {
    PlanRecord record;
    record.replan = replan;
    record.from_steps = perceived.configuration_steps;
    search::SearchOptions options = config_.search;
    Outcome outcome;
    if (!planner_) {
      planner_.emplace(
          Planner::from_ast(domain_, codec_.problem("perceived", perceived.configuration_steps, config_.goal_steps)));
      const Outcome grounded = planner_->ground();
      if (!grounded.ok()) {
        planner_.reset();
        throw LoopError(LoopError::Kind::no_plan, "cannot ground the perceived problem: " + grounded.message,
                        search::Status::unsupported);
      }
      binding_ = codec_.bind(planner_->task());
      options.pruner = pruner(perceived.configuration_steps);
      outcome = planner_->solve(options);
    } else {
      options.pruner = pruner(perceived.configuration_steps);
      planner_->set_budget({});
      outcome = planner_->solve_from(binding_.initial_facts(perceived.configuration_steps), options);
    }
    record.problem_pddl = pddl::write_problem(planner_->problem());
    record.engine = outcome.engine;
    record.statistics = outcome.statistics;
    if (!outcome.solved())
      throw LoopError(LoopError::Kind::no_plan,
                      std::string("no plan from the perceived configuration: ") + to_string(outcome.code) +
                          (outcome.message.empty() ? "" : " (" + outcome.message + ")"),
                      outcome.status.value_or(search::Status::unsupported));
    record.plan_ipc = plan::write_plan(outcome.plan);

    // The independent witness: a plan the lifted validator rejects is never executed.
    const plan::ValidationResult validation = planner_->validate(outcome.plan);
    if (!validation.valid)
      throw LoopError(LoopError::Kind::invalid_plan, "the planner's plan failed validation: " + validation.summary());

    const articulated::DecodedProblem decoded = codec_.decoded(perceived.configuration_steps, config_.goal_steps);
    record.steps = articulated::decode_plan(decoded, outcome.plan);
    record.optimal_length =
        articulated::optimal_plan_length(decoded.initial_absolute, decoded.goal_absolute, decoded.granularity_deg);
    if (config_.plan_motions && config_.collision_geometry) {
      robot::MotionOptions motion;
      motion.targets = config_.targets;
      robot::MotionResult motions =
          robot::plan_motions(config_.arms, config_.scene, *config_.collision_geometry, config_.object.object,
                              decoded.initial_absolute, record.steps, motion);
      if (!motions.ok())
        throw LoopError(LoopError::Kind::unreachable,
                        "the plan's motions cannot be made:\n  " + motions.describe_failures());
      record.targets = std::move(motions.targets);
      record.trajectory = std::move(motions.trajectory);
      return record;
    }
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
  // The object lies on the table: configurations where it would lie on itself are not states of the world, and
  // those that leave the workspace could be neither seen nor reached. With the arms' motions planned, the search
  // also asks the arms whether they can execute each rotation (arm_pruner).
  search::StatePruner pruner(const std::vector<int>& initial_steps) {
    std::function<bool(const std::vector<double>&)> lies_flat;
    if (config_.collision_free || config_.workspace.bounded()) {
      const articulated::ArticulatedObject object = config_.object.object;
      const double clearance = config_.collision_free ? config_.link_clearance_m : -1;
      const LoopConfig::Workspace workspace = config_.workspace;
      lies_flat = [object, clearance, workspace](const std::vector<double>& absolute) {
        if (clearance >= 0 && self_colliding(object, absolute, clearance)) return false;
        if (!workspace.bounded()) return true;
        for (const articulated::Point2& p : articulated::chain_points(object, absolute))
          if (!workspace.contains(p.x, p.y)) return false;
        return true;
      };
    }
    if (config_.plan_motions && config_.ask_arms && config_.collision_geometry) {
      if (!rotations_)
        rotations_ = std::make_shared<robot::RotationTest>(config_.arms, config_.scene, *config_.collision_geometry,
                                                           config_.object.object, config_.targets);
      return arm_pruner(binding_, rotations_, config_.perception.granularity_deg, initial_steps, lies_flat);
    }
    if (!lies_flat) return {};
    return configuration_pruner(binding_, lies_flat);
  }

  const LoopConfig& config_;
  articulated::Codec codec_;
  std::string domain_path_;
  pddl::Domain domain_;
  std::optional<Planner> planner_;
  articulated::Codec::Binding binding_;
  std::shared_ptr<robot::RotationTest> rotations_;  ///< its caches serve every replan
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
  LoopPlanner planner(config);
  LoopResult result;

  // One reading: `frames_per_look` images fused; tags hidden by a gripper or a link seen unsteadily are expected
  // while the robot works, so the loop looks again (a bounded number of times) before it gives up.
  auto look = [&](std::size_t after_step) {
    perception::PerceptionOptions options = config.perception;
    for (std::size_t attempt = 0;; ++attempt) {
      options.held_links = executor.held_links();
      std::vector<cv::Mat> images;
      for (std::size_t i = 0; i < std::max<std::size_t>(1, config.frames_per_look); ++i)
        images.push_back(executor.capture());
      try {
        perception::Perception seen = images.size() == 1
                                          ? perception::perceive(images.front(), config.object, config.camera, options)
                                          : perception::perceive_frames(images, config.object, config.camera, options);
        if (observer != nullptr) observer->on_perceived(seen, after_step);
        return seen;
      } catch (const perception::PerceptionError& e) {
        const bool passing = e.only_occlusion() || e.kind() == perception::IssueKind::unstable_link;
        if (!passing || attempt >= config.look_again) throw;
        ++result.looked_again;
      }
    }
  };

  perception::Perception seen = config.first_perception ? *config.first_perception : look(0);
  if (config.first_perception && observer != nullptr) observer->on_perceived(seen, 0);
  result.initial_steps = seen.configuration_steps;
  std::size_t executed = 0;
  while (true) {
    if (seen.configuration_steps == config.goal_steps) {
      result.goal_reached = true;
      break;
    }
    if (result.plans.size() > config.max_replans) {
      result.reason =
          "the scene still disagreed with the plan after " + std::to_string(config.max_replans) + " replans; giving up";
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
      entry.action = step.action.str();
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
