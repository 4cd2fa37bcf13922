#pragma once
// The engines behind solve(), each a function of (compiled task, options, limits) returning an Outcome, and the
// registry entries that name them (registry.cpp).

#include <string>
#include <string_view>
#include <vector>

#include "artiplan/search/registry.hpp"
#include "artiplan/search/search.hpp"
#include "search/engine_base.hpp"
#include "search/search_context.hpp"

namespace artiplan::search::detail {

/// The running engine's option values: every option it declares, as given or by default (checked against the
/// registry before the engine starts, so a read of the wrong type or of an undeclared option is a bug).
class EngineSettings {
 public:
  EngineSettings() = default;
  explicit EngineSettings(EngineOptions values) : values_(std::move(values)) {}
  [[nodiscard]] std::int64_t integer(std::string_view name) const;
  [[nodiscard]] double real(std::string_view name) const;
  [[nodiscard]] bool flag(std::string_view name) const;
  [[nodiscard]] const std::string& choice(std::string_view name) const;
  /// flag(name) if the engine declares it, else `otherwise` (for code shared by several engines).
  [[nodiscard]] bool flag_or(std::string_view name, bool otherwise) const;

 private:
  const OptionValue& at(std::string_view name) const;
  EngineOptions values_;
};

/// Everything an engine run needs, built once per solve() call.
struct EngineInput {
  const CompiledTask& task;
  const SuccessorGenerator& generator;
  const SearchOptions& options;
  LimitGuard& guard;
  SearchContext& context;  ///< shared by every engine and stage of this solve() call
  const EngineSettings& settings;
};

/// A registry entry: what the engine declares, and how to run it.
struct EngineSpec {
  EngineInfo info;
  Outcome (*run)(const EngineInput&) = nullptr;
};
const std::vector<EngineSpec>& engine_specs();
const EngineSpec* find_spec(std::string_view name);
/// The engine's settings: `given` (checked with check_engine_options) over the declared defaults.
EngineSettings settings_for(const EngineInfo& info, const EngineOptions& given);
/// Runs the registered engine `name` with its default options on `in`'s task, limits and context (the stages of
/// a portfolio).
Outcome run_with_defaults(std::string_view name, const EngineInput& in);
/// The same with some options given (names and values the engine declares).
Outcome run_with_options(std::string_view name, const EngineInput& in, const EngineOptions& given);

/// What the task uses that `info` does not support, naming the engines that do; empty if nothing.
std::string missing_support(const EngineInfo& info, const task::Task& task);
/// solve() with the engine `spec`: its options and support checked, the task split into parts if asked.
SearchResult solve_with(const EngineSpec& spec, const task::Task& task, const SearchOptions& options);

Outcome run_bfs(const EngineInput& in);
Outcome run_iw(const EngineInput& in, int max_width);
Outcome run_siw(const EngineInput& in, int max_width);
Outcome run_bfws(const EngineInput& in);
Outcome run_agenda(const EngineInput& in);
/// Greedy best-first search with the heuristic and preferred-operator settings of `in`.
Outcome run_gbfs(const EngineInput& in, bool lazy);
/// A* (weight 1) or weighted A*, optionally bounded (states with g >= bound are pruned).
Outcome run_astar(const EngineInput& in, double weight, const std::string& heuristic,
                  std::int64_t cost_bound = std::numeric_limits<std::int64_t>::max());
/// LAMA's first iteration: lazy greedy search alternating hFF and landmark-count queues (see lama.hpp).
Outcome run_lama(const EngineInput& in);
Outcome run_auto(const EngineInput& in);
/// Keeps improving a first plan until the limit or optimality: LAMA's restarts (lazy weighted A* over hFF and
/// landmark count with weights 5, 3, 2, 1, each bounded by the best cost so far), then A* with LM-cut.
Outcome run_anytime(const EngineInput& in, Outcome first);

}  // namespace artiplan::search::detail
