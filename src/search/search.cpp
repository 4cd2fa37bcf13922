// The front door: option and support checks against the registry, limits, decomposition, anytime mode.

#include "artiplan/search/search.hpp"

#include <algorithm>
#include <functional>
#include <memory>
#include <new>
#include <stdexcept>
#include <utility>

#include "artiplan/search/heuristic.hpp"
#include "search/compiled_task.hpp"
#include "search/decomposition.hpp"
#include "search/engines.hpp"
#include "search/successor_generator.hpp"

namespace artiplan::search {

const char* to_string(Status status) {
  switch (status) {
    case Status::solved:
      return "solved";
    case Status::unsolvable:
      return "unsolvable";
    case Status::not_found:
      return "no plan found";
    case Status::time_limit:
      return "time limit";
    case Status::memory_limit:
      return "memory limit";
    case Status::unsupported:
      return "unsupported";
  }
  return "unknown";
}

namespace {

using detail::EngineInput;
using detail::EngineSettings;
using detail::EngineSpec;
using detail::Outcome;

SearchResult refuse(const std::string& engine, std::string message) {
  SearchResult result;
  result.status = Status::unsupported;
  result.engine = engine;
  result.message = std::move(message);
  return result;
}

// Runs the engine on a compiled task; `compile` builds it (or hands out a prepared one) inside the limit guard, so
// that the time it takes counts against the limit.
template <typename Compile>
SearchResult run_compiled(const SearchOptions& given, const EngineSpec& spec, Compile compile) {
  const EngineSettings settings = detail::settings_for(spec.info, given.engine_options);
  SearchOptions options = given;
  if (options.limits.memory_mib != 0 && options.limits.memory_baseline_bytes == 0)
    options.limits.memory_baseline_bytes = detail::resident_bytes();
  SearchResult result;
  result.engine = spec.info.name;
  detail::LimitGuard guard(options.limits, options.observer, result.statistics);
  try {
    const auto [compiled_pointer, generator_pointer] = compile();
    const detail::CompiledTask& compiled = *compiled_pointer;
    const detail::SuccessorGenerator& generator = *generator_pointer;
    detail::SearchContext context(compiled, generator);
    const EngineInput input{compiled, generator, options, guard, context, settings};
    // Building the compiled task and the generator of a task with millions of conditional effects takes a
    // while: an engine is not started when that has used up the time.
    Outcome outcome;
    if (guard.out_of_time())
      outcome.status = Status::time_limit;
    else
      outcome = spec.run(input);
    if (outcome.status == Status::solved && options.anytime)
      outcome = detail::run_anytime(input, std::move(outcome));
    else if (outcome.status == Status::solved && options.observer != nullptr)
      options.observer->on_plan(outcome.plan, outcome.cost);
    // An incomplete engine's "no plan" is not a proof: say so in the status, not only in the message.
    result.status = outcome.status == Status::unsolvable && !outcome.complete ? Status::not_found : outcome.status;
    result.plan = std::move(outcome.plan);
    result.cost = outcome.cost;
    result.message = std::move(outcome.message);
    if (!outcome.engine.empty()) result.engine = outcome.engine;
    result.stages = std::move(outcome.stages);
  } catch (const std::bad_alloc&) {
    result = SearchResult{Status::memory_limit, {}, 0, result.statistics, spec.info.name, "out of memory", {}};
  } catch (const std::length_error& e) {
    result = SearchResult{Status::memory_limit, {}, 0, result.statistics, spec.info.name, e.what(), {}};
  }
  if (result.status == Status::time_limit && result.message.empty()) result.message = "time limit reached";
  if (result.status == Status::memory_limit && result.message.empty()) result.message = "memory limit reached";
  result.statistics.search_seconds = guard.elapsed();
  result.statistics.total_seconds = result.statistics.search_seconds;
  return result;
}

SearchResult run_engine(const task::Task& task, const SearchOptions& options, const EngineSpec& spec) {
  std::unique_ptr<detail::CompiledTask> compiled;
  std::unique_ptr<detail::SuccessorGenerator> generator;
  return run_compiled(options, spec, [&] {
    compiled = std::make_unique<detail::CompiledTask>(task);
    generator = std::make_unique<detail::SuccessorGenerator>(*compiled);
    return std::pair{compiled.get(), generator.get()};
  });
}

// Whether the product of the variables' domain sizes is at most `bound` (every state of the task, reachable or not).
bool state_space_at_most(const task::Task& task, std::uint64_t bound) {
  std::uint64_t states = 1;
  for (const task::Variable& v : task.variables()) {
    states *= v.domain_size();
    if (states > bound) return false;
  }
  return true;
}

// The refusal for an engine that cannot take these options or this task; empty if it can.
std::string refusal_reason(const EngineSpec& spec, const task::Task& task, const SearchOptions& options) {
  if (std::string problem = check_engine_options(spec.info.name, options.engine_options); !problem.empty())
    return problem;
  if (!(options.limits.time_seconds > 0)) return "the time limit must be positive";
  return detail::missing_support(spec.info, task);
}

}  // namespace

namespace detail {

std::string missing_support(const EngineInfo& info, const task::Task& task) {
  std::vector<std::pair<std::string, bool EngineInfo::*>> needs;
  if (task.has_conditional_effects()) needs.push_back({"conditional effects", &EngineInfo::conditional_effects});
  if (task.has_axioms()) needs.push_back({"derived predicates (axioms)", &EngineInfo::axioms});
  for (const auto& [what, flag] : needs) {
    if (info.*flag) continue;
    std::string able;
    for (const EngineInfo& e : engines())
      if (e.*flag) able += (able.empty() ? "" : ", ") + e.name;
    return "engine '" + info.name + "' does not support " + what + ", which this task uses; engines that do: " + able;
  }
  return {};
}

SearchResult solve_with(const EngineSpec& spec, const task::Task& task, const SearchOptions& options) {
  if (std::string problem = refusal_reason(spec, task, options); !problem.empty())
    return refuse(spec.info.name, std::move(problem));
  if (options.decompose && !options.pruner) {
    // `auto` solves a part whose whole state space is tiny by breadth-first search: it is optimal, and cheaper
    // than starting the portfolio once per part (the basic articulated model splits into one part per joint).
    const EngineSpec* bfs = spec.info.name == "auto" ? find_spec("bfs") : nullptr;
    auto solve_part = [&](const task::Task& part, const SearchOptions& o) {
      if (bfs != nullptr && !part.has_action_costs() && state_space_at_most(part, 4096))
        return run_engine(part, o, *bfs);
      return run_engine(part, o, spec);
    };
    if (auto split = solve_by_parts(task, options, solve_part)) return *split;
  }
  return run_engine(task, options, spec);
}

}  // namespace detail

SearchResult solve(const task::Task& task, const SearchOptions& options) {
  const EngineSpec* spec = detail::find_spec(options.engine);
  if (spec == nullptr) return refuse(options.engine, check_engine_options(options.engine, {}));
  return detail::solve_with(*spec, task, options);
}

struct PreparedTask::Impl {
  explicit Impl(const task::Task& task) : compiled(task), generator(compiled) {}
  detail::CompiledTask compiled;
  detail::SuccessorGenerator generator;
};

PreparedTask::PreparedTask(const task::Task& task) : impl_(std::make_unique<Impl>(task)) {}
PreparedTask::~PreparedTask() = default;
void PreparedTask::refresh_initial_state() {
  impl_->compiled.refresh_initial_state();
}
const task::Task& PreparedTask::task() const {
  return impl_->compiled.task;
}

SearchResult solve(PreparedTask& prepared, const SearchOptions& options) {
  const EngineSpec* spec = detail::find_spec(options.engine);
  if (spec == nullptr) return refuse(options.engine, check_engine_options(options.engine, {}));
  if (std::string problem = refusal_reason(*spec, prepared.task(), options); !problem.empty())
    return refuse(spec->info.name, std::move(problem));
  return run_compiled(options, *spec, [&] { return std::pair{&prepared.impl_->compiled, &prepared.impl_->generator}; });
}

}  // namespace artiplan::search
