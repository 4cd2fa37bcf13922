#pragma once
// What every engine shares: the limits (time, memory) checked from inside the loop, the pruner, the state
// registry with search nodes kept outside the states, successor generation and plan extraction.

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "artiplan/search/search.hpp"
#include "search/compiled_task.hpp"
#include "search/object_symmetry.hpp"
#include "search/state_registry.hpp"
#include "search/successor_generator.hpp"
#include "search/transition.hpp"

namespace artiplan::search::detail {

using Clock = std::chrono::steady_clock;

/// The time and memory budget of one solve() call, shared by the engines it runs one after another.
class LimitGuard {
 public:
  LimitGuard(const Limits& limits, Observer* observer, Statistics& statistics);
  /// Called often (every expansion, every generated state): reads the clock and the memory in use every so
  /// many calls, fewer the longer the calls take (at least every ~1 ms when one call costs that much).
  /// Returns the limit that was hit, if any; always time_limit once expired().
  /// `bytes_in_use` is a callable returning the engine's memory, asked only when the limits are actually read, so
  /// that the calls in between cost an increment and a compare.
  template <typename MemoryInUse>
  std::optional<Status> check(const MemoryInUse& bytes_in_use) {
    if (expired_) return Status::time_limit;
    if (++calls_ < next_check_) return std::nullopt;
    return check_now(bytes_in_use());
  }
  std::optional<Status> check_now(std::size_t bytes_in_use);
  /// Reads the clock: true (and from then on expired()) once the time limit has passed. For the polls inside
  /// long computations (heuristic evaluations, see interrupt()).
  bool out_of_time();
  /// Whether the time limit was found passed, by check() or out_of_time().
  [[nodiscard]] bool expired() const { return expired_; }
  /// A stop function for Heuristic::set_interrupt() watching this guard's time limit (the guard must outlive
  /// the heuristic's evaluations).
  [[nodiscard]] std::function<bool()> interrupt() {
    return [this] { return out_of_time(); };
  }
  [[nodiscard]] double elapsed() const;
  [[nodiscard]] double remaining() const { return time_limit_ - elapsed(); }
  [[nodiscard]] Statistics& statistics() { return statistics_; }
  [[nodiscard]] Observer* observer() const { return observer_; }
  /// Memory held by engines that finished but whose results are still alive (added to every check).
  std::size_t retained_bytes = 0;
  /// Taking turns with other stages (interleaving.hpp): once the clock passes `end`, the next limit check
  /// calls `pause`, which blocks until this stage's next turn and returns false when the stage must stop (its
  /// checks then report time_limit). Set before the stage starts and, for `end`, before each turn.
  void set_turns(std::function<bool()> pause) { pause_ = std::move(pause); }
  void set_slice_end(Clock::time_point end) { slice_end_ = end; }
  /// The engine estimate passed to the last check that read the limits.
  [[nodiscard]] std::size_t last_engine_bytes() const { return last_engine_bytes_; }
  void message(const std::string& text) const {
    if (observer_ != nullptr) observer_->on_message(text);
  }

 private:
  Clock::time_point start_;
  double time_limit_;
  std::size_t memory_limit_bytes_;
  std::size_t memory_baseline_bytes_;
  std::size_t last_engine_bytes_ = 0;
  std::size_t resident_bytes_ = 0;  // the last reading
  Clock::time_point last_resident_read_;
  Observer* observer_;
  Statistics& statistics_;
  std::uint64_t calls_ = 0;
  std::uint64_t next_check_ = 0;
  std::uint64_t interval_ = 1;  ///< calls between two clock reads, adapted to how long the calls take
  bool expired_ = false;
  std::function<bool()> pause_;
  Clock::time_point slice_end_ = Clock::time_point::max();
  /// Pauses when the slice is over; false when the stage must stop.
  bool take_turn(Clock::time_point now);
  Clock::time_point last_check_;
  Clock::time_point last_progress_;
};

/// The outcome of one engine run.
struct Outcome {
  Status status = Status::unsolvable;
  std::vector<std::uint32_t> plan;
  std::int64_t cost = 0;
  std::string message;
  bool complete = true;                 ///< false: the engine is incomplete, so "unsolvable" only means "no plan found"
  std::string engine;                   ///< set by portfolios: the engine that produced this outcome
  std::vector<StageStatistics> stages;  ///< set by portfolios
};

/// Adapts a packed state to the public StateView (for the pruner).
class PackedStateView final : public StateView {
 public:
  explicit PackedStateView(const CompiledTask& task) : task_(task) {}
  void reset(const Word* state) { state_ = state; }
  [[nodiscard]] bool holds(task::FactId fact) const override {
    const task::FactInfo& info = task_.task.fact(fact);
    return task_.layout.get(state_, info.variable) == info.value;
  }
  [[nodiscard]] std::uint32_t value(task::VariableId variable) const override {
    return task_.layout.get(state_, variable);
  }

 private:
  const CompiledTask& task_;
  const Word* state_ = nullptr;
};

/// Shared parts of the engines; the search loops live in the subclasses.
/// The resident set of this process in bytes (from /proc/self/statm), or 0 where it cannot be read.
std::size_t resident_bytes();

class SearchBase {
 public:
  SearchBase(const CompiledTask& task, const SuccessorGenerator& generator, const SearchOptions& options,
             LimitGuard& guard);
  /// Records the bytes per state and per node of this run in the statistics (when it is the largest so far).
  ~SearchBase();
  SearchBase(const SearchBase&) = delete;
  SearchBase& operator=(const SearchBase&) = delete;
  /// Stores every generated state as its canonical form under `symmetry` (null: as it is); plans are mapped
  /// back to the original objects.
  /// With `clearing`, stored states also drop their idle variables (for searches that read nothing but the
  /// state's applicable operators and goal test: bfs), and with junk pruning what junk objects' pruned operators
  /// read (idle_variables.hpp; the search is then incomplete).
  void use_symmetry(const ObjectSymmetry* symmetry, IdleVariables::Clearing clearing = IdleVariables::Clearing::off) {
    symmetry_ = symmetry;
    symmetry_workspace_.clearing = clearing;
  }

 protected:
  /// Interns `state` as a root (no parent); no_state when the pruner rejects it.
  StateId add_root(const Word* state);
  /// Computes the successor of `parent` under `op` into scratch() and interns it. Returns no_state if the
  /// pruner rejected it; `is_new` tells whether the registry had not seen it. Counts `generated`.
  StateId generate(StateId parent, std::uint32_t op, bool& is_new);
  /// Sets the node of a state reached from `parent` by `op` with cost g.
  void set_node(StateId state, StateId parent, std::uint32_t op, std::int64_t g);
  [[nodiscard]] std::vector<std::uint32_t> extract_plan(StateId goal) const;
  [[nodiscard]] std::int64_t plan_cost(const std::vector<std::uint32_t>& plan) const;
  /// The operators applicable in `state`, written to applicable_; under a symmetry, without those whose
  /// successors are swaps of another's.
  void collect_applicable(const Word* state);
  /// The facts that hold in a state (for heuristics), written to true_facts_.
  void collect_true_facts(const Word* state);
  /// Bytes held by this search (registry, nodes, scratch); engines add their open lists.
  [[nodiscard]] std::size_t base_memory_bytes() const;
  [[nodiscard]] std::int64_t op_cost(std::uint32_t op) const { return unit_cost_ ? 1 : task_.operators[op].cost; }

  const CompiledTask& task_;
  const SuccessorGenerator& generator_;
  const SearchOptions& options_;
  LimitGuard& guard_;
  Statistics& stats_;
  Transition transition_;
  StateRegistry registry_;
  std::vector<StateId> parent_;
  std::vector<std::uint32_t> parent_op_;
  std::vector<std::int64_t> g_;
  std::vector<Word> scratch_;
  std::vector<std::uint32_t> applicable_;
  std::vector<task::FactId> true_facts_;
  PackedStateView view_;
  bool unit_cost_;
  const ObjectSymmetry* symmetry_ = nullptr;
  ObjectSymmetry::Workspace symmetry_workspace_;

 private:
  void grow_nodes();
};

/// The facts that hold in a packed state (derived ones included), in variable order.
void collect_true_facts(const CompiledTask& task, const Word* state, std::vector<task::FactId>& out);

/// Cost of a plan in the task's own metric (unit when the task has no action costs).
std::int64_t plan_cost(const CompiledTask& task, const std::vector<std::uint32_t>& plan);

}  // namespace artiplan::search::detail
