#include "run.hpp"

#include <algorithm>
#include <chrono>
#include <exception>

#include "artiplan/articulated/decoding.hpp"
#include "artiplan/articulated/generator.hpp"
#include "artiplan/pddl/parser.hpp"
#include "artiplan/plan/validator.hpp"
#include "artiplan/search/search.hpp"
#include "artiplan/task/grounder.hpp"

namespace artiplan::experiments {

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Valid against the lifted model, and physically reaching the goal configuration.
bool check_plan(const pddl::Domain& domain, const pddl::Problem& problem, const articulated::DecodedProblem& decoded,
                const task::Task& task, const std::vector<task::OperatorId>& operators, std::string& why) {
  plan::Plan steps;
  for (task::OperatorId op : operators) {
    const task::OperatorView view = task.op(op);
    steps.push_back(plan::PlanStep{std::string(view.name), {view.arguments.begin(), view.arguments.end()}, {}});
  }
  const plan::ValidationResult validation = plan::validate(domain, problem, steps);
  if (!validation.valid) {
    why = validation.summary();
    return false;
  }
  const auto decoded_steps = articulated::decode_plan(decoded, steps);
  const auto& final_configuration =
      decoded_steps.empty() ? decoded.initial_absolute : decoded_steps.back().absolute_after;
  if (final_configuration != decoded.goal_absolute) {
    why = "the decoded plan does not reach the goal configuration";
    return false;
  }
  return true;
}

}  // namespace

Domains load_domains(const std::string& directory) {
  return Domains{pddl::load_domain(directory + "/" + articulated::domain_path(articulated::Model::basic)),
                 pddl::load_domain(directory + "/" + articulated::domain_path(articulated::Model::conditional))};
}

std::vector<RunRecord> run_instance(const Domains& domains, const InstanceSpec& instance,
                                    const std::vector<std::string>& engines, const std::vector<std::string>& skip,
                                    const RunOptions& options) {
  const pddl::Domain& domain = instance.model == articulated::Model::basic ? domains.basic : domains.conditional;
  articulated::GeneratorOptions generator;
  generator.model = instance.model;
  generator.joints = instance.joints;
  generator.granularity_deg = instance.granularity_deg;
  generator.seed = instance.seed;

  RunRecord base;
  base.instance = instance;
  std::vector<RunRecord> records;
  auto fail_all = [&](const std::string& why) {
    for (const std::string& engine : engines) {
      RunRecord r = base;
      r.engine = engine;
      r.status = "error";
      r.message = why;
      records.push_back(r);
    }
    return records;
  };

  const auto start = std::chrono::steady_clock::now();
  pddl::Problem problem;
  articulated::DecodedProblem decoded;
  task::Task task;
  try {
    problem = pddl::load_problem_string(articulated::generate_problem(generator), domain, "<generated>");
    decoded = articulated::decode_problem(domain, problem);
    base.optimal_length =
        articulated::optimal_plan_length(decoded.initial_absolute, decoded.goal_absolute, decoded.granularity_deg);
    task = task::ground(domain, problem);
  } catch (const std::bad_alloc&) {
    return fail_all("out of memory while grounding");
  } catch (const std::exception& e) {
    return fail_all(e.what());
  }
  base.ground_seconds = seconds_since(start);
  base.operators = task.num_operators();
  base.conditional_effects = task.num_conditional_effects();

  for (const std::string& engine : engines) {
    RunRecord r = base;
    r.engine = engine;
    if (std::find(skip.begin(), skip.end(), engine) != skip.end()) {
      r.status = "skipped";
      r.message = "ran out of time or memory on every instance of a smaller size";
      records.push_back(r);
      continue;
    }
    search::SearchOptions search_options;
    search_options.engine = engine;
    search_options.limits.time_seconds = options.time_limit_seconds;
    search_options.limits.memory_mib = options.memory_limit_mib;
    try {
      const search::SearchResult result = search::solve(task, search_options);
      r.status = search::to_string(result.status);
      r.search_seconds = result.statistics.total_seconds;
      r.expanded = result.statistics.expanded;
      r.generated = result.statistics.generated;
      r.message = result.message;
      if (result.status == search::Status::solved) {
        r.plan_length = result.plan.size();
        r.valid = check_plan(domain, problem, decoded, task, result.plan, r.message);
      }
    } catch (const std::bad_alloc&) {
      r.status = "memory limit";
      r.message = "out of memory";
    } catch (const std::exception& e) {
      r.status = "error";
      r.message = e.what();
    }
    r.total_seconds = r.ground_seconds + r.search_seconds;
    records.push_back(r);
  }
  return records;
}

}  // namespace artiplan::experiments
