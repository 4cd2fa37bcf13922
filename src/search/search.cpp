// The front door: engine registry, option and capability checks, limits, decomposition, anytime mode.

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
#include "search/optimal/astar_scp.hpp"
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
using detail::Outcome;

struct EngineSpec {
  EngineInfo info;
  Outcome (*run)(const EngineInput&);
};

// An immutable table of capabilities (no state: two planners in one process share nothing through it).
const std::vector<EngineSpec>& engine_table() {
  static const std::vector<EngineSpec> table = {
      {{"auto", "the default: interleaved portfolio (goal agenda, LAMA, BFWS, lazy and eager greedy hFF)", true, true,
        true, false},
       [](const EngineInput& in) { return detail::run_auto(in); }},
      {{"lama",
        "LAMA's search: lazy greedy best-first alternating hFF and landmark-count queues with preferred "
        "operators and boosting; with --anytime, restarts weighted A* (5, 3, 2, 1) as LAMA does",
        true, true, true, false},
       [](const EngineInput& in) { return detail::run_lama(in); }},
      {{"bfs", "breadth-first search: optimal in plan length (ignores action costs)", true, true, false, true},
       [](const EngineInput& in) { return detail::run_bfs(in); }},
      {{"iw", "iterated width IW(1)..IW(k), k = --width; incomplete", true, true, false, false},
       [](const EngineInput& in) { return detail::run_iw(in, in.options.width); }},
      {{"siw", "serialised IW: IW(1)..IW(k) from goal to goal; incomplete", true, true, false, false},
       [](const EngineInput& in) { return detail::run_siw(in, in.options.width); }},
      {{"bfws", "best-first width search BFWS(f5): novelty over goal count and relaxed-plan facts", true, true, false,
        false},
       [](const EngineInput& in) { return detail::run_bfws(in); }},
      {{"agenda", "best-first search along a goal agenda (reasonable goal orderings), novelty within stages", true,
        true, false, false},
       [](const EngineInput& in) { return detail::run_agenda(in); }},
      {{"gbfs", "eager greedy best-first search (hFF by default, or --heuristic), preferred operators", true, true,
        true, false},
       [](const EngineInput& in) { return detail::run_gbfs(in, false); }},
      {{"lazy-gbfs", "lazy greedy best-first search (hFF by default), preferred operators", true, true, true, false},
       [](const EngineInput& in) { return detail::run_gbfs(in, true); }},
      {{"astar", "A* (LM-cut by default, or hmax); --weight W > 1 makes it weighted A*", true, true, true, true},
       [](const EngineInput& in) {
         const std::string h = in.options.heuristic.empty() ? "lmcut" : in.options.heuristic;
         return detail::run_astar(in, in.options.weight, h);
       }},
      {{"astar-scp", "A* with pattern databases over variable pairs, saturated cost partitioning; optimal", true, true,
        true, true},
       [](const EngineInput& in) { return detail::run_astar_scp(in); }},
      {{"wastar", "weighted A* (weight --weight, 3 if not given; hFF by default)", true, true, true, false},
       [](const EngineInput& in) {
         const std::string h = in.options.heuristic.empty() ? "ff" : in.options.heuristic;
         return detail::run_astar(in, in.options.weight == 1.0 ? 3.0 : in.options.weight, h);
       }},
  };
  return table;
}

std::string engine_list() {
  std::string names;
  for (const EngineSpec& e : engine_table()) names += (names.empty() ? "" : ", ") + e.info.name;
  return names;
}

SearchResult refuse(const std::string& engine, std::string message) {
  SearchResult result;
  result.status = Status::unsupported;
  result.engine = engine;
  result.message = std::move(message);
  return result;
}

/// What the task uses that `info` does not support, and which engines do; empty if nothing.
std::string missing_support(const EngineInfo& info, const task::Task& task) {
  std::vector<std::pair<std::string, bool EngineInfo::*>> needs;
  if (task.has_conditional_effects()) needs.push_back({"conditional effects", &EngineInfo::conditional_effects});
  if (task.has_axioms()) needs.push_back({"derived predicates (axioms)", &EngineInfo::axioms});
  for (const auto& [what, flag] : needs) {
    if (info.*flag) continue;
    std::string able;
    for (const EngineSpec& e : engine_table())
      if (e.info.*flag) able += (able.empty() ? "" : ", ") + e.info.name;
    return "engine '" + info.name + "' does not support " + what + ", which this task uses; engines that do: " + able;
  }
  return {};
}

std::string check_options(const SearchOptions& options) {
  if (options.width < 1 || options.width > 2) return "width must be 1 or 2 (got " + std::to_string(options.width) + ")";
  if (!(options.weight >= 1.0)) return "weight must be at least 1";
  if (!options.heuristic.empty()) {
    const std::vector<std::string> names = heuristic_names();
    if (std::find(names.begin(), names.end(), options.heuristic) == names.end()) {
      std::string list;
      for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
      return "unknown heuristic '" + options.heuristic + "'; heuristics: " + list;
    }
  }
  if (!(options.limits.time_seconds > 0)) return "the time limit must be positive";
  return {};
}

// Runs the engine on a compiled task; `compile` builds it (or hands out a prepared one) inside the limit guard, so
// that the time it takes counts against the limit.
template <typename Compile>
SearchResult run_compiled(const SearchOptions& given, const EngineSpec& spec, Compile compile) {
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
    const EngineInput input{compiled, generator, options, guard, context};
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

}  // namespace

std::vector<EngineInfo> engines() {
  std::vector<EngineInfo> infos;
  for (const EngineSpec& e : engine_table()) infos.push_back(e.info);
  return infos;
}

namespace {
// The engine `options` name, if it exists and can handle `task`; otherwise the refusal to return.
const EngineSpec* find_engine(const task::Task& task, const SearchOptions& options, SearchResult& refusal) {
  const auto& table = engine_table();
  const auto spec =
      std::find_if(table.begin(), table.end(), [&](const EngineSpec& e) { return e.info.name == options.engine; });
  std::string problem;
  if (spec == table.end())
    problem = "unknown engine '" + options.engine + "'; engines: " + engine_list();
  else if (problem = check_options(options); problem.empty())
    problem = missing_support(spec->info, task);
  if (problem.empty()) return &*spec;
  refusal = refuse(options.engine, problem);
  return nullptr;
}
}  // namespace

SearchResult solve(const task::Task& task, const SearchOptions& options) {
  SearchResult refusal;
  const EngineSpec* spec = find_engine(task, options, refusal);
  if (spec == nullptr) return refusal;
  if (options.decompose && !options.pruner) {
    if (auto split = detail::solve_by_parts(
            task, options, [&](const task::Task& part, const SearchOptions& o) { return run_engine(part, o, *spec); }))
      return *split;
  }
  return run_engine(task, options, *spec);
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
  SearchResult refusal;
  const EngineSpec* spec = find_engine(prepared.task(), options, refusal);
  if (spec == nullptr) return refusal;
  return run_compiled(options, *spec, [&] { return std::pair{&prepared.impl_->compiled, &prepared.impl_->generator}; });
}

}  // namespace artiplan::search
