#pragma once
// The search front door: solve a grounded Task with a named engine, under limits, with an observer.

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "artiplan/search/registry.hpp"
#include "artiplan/task/task.hpp"

namespace artiplan::search {

/// How a search ended. `unsolvable` is a proof (a complete engine exhausted the space, under the embedding
/// program's pruner if there is one); `not_found` is an incomplete engine (IW, SIW) giving up, which proves nothing.
enum class Status { solved, unsolvable, not_found, time_limit, memory_limit, unsupported };
const char* to_string(Status status);

/// Read access to a state during search, for embedding programs' pruning tests.
class StateView {
 public:
  virtual ~StateView() = default;
  [[nodiscard]] virtual bool holds(task::FactId fact) const = 0;
  [[nodiscard]] virtual std::uint32_t value(task::VariableId variable) const = 0;
};

/// Returns false to prune a state (e.g. a configuration that is not collision-free). Called by every engine on
/// every generated state before it is kept; the initial state is checked too.
using StatePruner = std::function<bool(const StateView&)>;

struct Statistics {
  std::uint64_t expanded = 0;
  std::uint64_t generated = 0;
  std::uint64_t evaluated = 0;
  std::uint64_t pruned = 0;  ///< states the pruner refused, and dead ends bfs with symmetry recognised
  double search_seconds = 0;
  double total_seconds = 0;
  std::size_t peak_memory_bytes = 0;    ///< the largest engine estimate (registry, nodes, open lists, novelty tables)
  std::size_t peak_resident_bytes = 0;  ///< the largest resident set of the process seen (read with a memory limit)
  std::uint64_t states = 0;             ///< states stored by the largest engine run
  double bytes_per_state = 0;           ///< its state registry (packed states and hash table) per state
  double bytes_per_node = 0;            ///< the rest of its estimate (nodes, open lists, tables) per state
};

/// Progress reports; the search loop itself prints nothing.
class Observer {
 public:
  virtual ~Observer() = default;
  virtual void on_progress(const Statistics& /*statistics*/) {}
  /// A plan was found (in anytime mode: each better plan).
  virtual void on_plan(const std::vector<task::OperatorId>& /*plan*/, std::int64_t /*cost*/) {}
  virtual void on_message(const std::string& /*text*/) {}
};

/// The memory limit counts what the process really holds: its resident set (read from /proc/self/statm every
/// few milliseconds) minus `memory_baseline_bytes`, plus the running engine's own estimate as the margin for its
/// next doubling. Where the resident set cannot be read, the engines' estimates alone are counted (twice).
struct Limits {
  double time_seconds = std::numeric_limits<double>::infinity();
  std::size_t memory_mib = 0;  ///< 0: no limit
  /// Resident bytes not counted against memory_mib (what the embedding program held before); 0: the resident
  /// set when solve() starts.
  std::size_t memory_baseline_bytes = 0;
};

struct SearchOptions {
  std::string engine = "auto";  ///< one of engines() (artiplan/search/registry.hpp)
  /// The engine's own options, by name: only those it declares (EngineInfo::options), each of its type and in
  /// its range; the others take their defaults.
  EngineOptions engine_options;
  Limits limits;
  bool anytime = false;          ///< any engine: after the first plan, keep improving its cost until the time limit
  Observer* observer = nullptr;  ///< not owned; may be null
  StatePruner pruner;            ///< may be empty
  /// Split a task whose variables fall into independent parts (no operator, goal or axiom links them) and
  /// solve each part on its own, concatenating the plans (optimal parts give an optimal whole). Never done
  /// when a pruner is set, since it sees whole states.
  bool decompose = true;
};

/// What one stage of a portfolio (`auto`) did: stages take turns, so every started stage has a line.
struct StageStatistics {
  std::string engine;
  Status status = Status::time_limit;  ///< time_limit also for a stage stopped because another one finished first
  std::uint32_t turns = 0;             ///< slices it was given
  double seconds = 0;                  ///< time it ran (paused time not counted)
  std::uint64_t expanded = 0;
};

struct SearchResult {
  Status status = Status::unsupported;
  std::vector<task::OperatorId> plan;  ///< operator ids, in order
  std::int64_t cost = 0;
  Statistics statistics;
  std::string engine;                   ///< the engine that produced the result (for auto: the one that solved)
  std::string message;                  ///< why, for anything but solved
  std::vector<StageStatistics> stages;  ///< for portfolios: one entry per stage started, in stage order
};

/// Solves a task. Never throws for search outcomes. An unknown engine, options the engine does not take
/// (check_engine_options) or a task using what the engine does not support yield Status::unsupported with a
/// message naming what is wrong and, for a missing feature, which engines have it.
SearchResult solve(const task::Task& task, const SearchOptions& options);

/// A task compiled once for repeated searches (replanning): the packed layout, the compiled operators and the
/// successor generator are kept; refresh_initial_state() re-reads only the task's initial state. The task must
/// outlive it and must not change but through Task::replace_initial.
class PreparedTask {
 public:
  explicit PreparedTask(const task::Task& task);
  ~PreparedTask();
  PreparedTask(const PreparedTask&) = delete;
  PreparedTask& operator=(const PreparedTask&) = delete;
  /// Call after Task::replace_initial.
  void refresh_initial_state();
  [[nodiscard]] const task::Task& task() const;

 private:
  friend SearchResult solve(PreparedTask& prepared, const SearchOptions& options);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// solve() on a prepared task: the same engines and outcomes, without compiling the task again. The task is not
/// split into independent parts (SearchOptions::decompose is ignored).
SearchResult solve(PreparedTask& prepared, const SearchOptions& options);

}  // namespace artiplan::search
