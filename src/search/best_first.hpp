#pragma once
// Best-first search over lexicographic keys, eager or lazy, with an optional preferred-operator queue.
// The key comes from a NodeEvaluator, so the same loop is greedy best-first (key h), A* and weighted A*
// (g + w·h, then h), and best-first width search (novelty, then goal counts).

#include <array>
#include <cstdint>
#include <queue>
#include <span>
#include <vector>

#include "search/engine_base.hpp"
#include "search/type_buckets.hpp"

namespace artiplan::search::detail {

using Key = std::array<std::int64_t, 3>;

class NodeEvaluator {
 public:
  virtual ~NodeEvaluator() = default;
  /// Fills `key` for a state reached with path cost g from `parent` (no_state for the root). Returns false
  /// for a dead end (the state is dropped).
  virtual bool evaluate(const Word* state, const Word* parent, std::int64_t g, Key& key) = 0;
  /// Preferred operators of the state last evaluated (empty when the evaluator has none).
  [[nodiscard]] virtual std::span<const std::uint32_t> preferred() const { return {}; }
  [[nodiscard]] virtual std::size_t memory_bytes() const { return 0; }
};

struct BestFirstConfig {
  bool lazy = false;                     ///< evaluate a state when it is expanded, with its parent's key until then
  bool preferred_operators = false;      ///< a second open list for successors by preferred operators
  bool reopen = false;                   ///< reopen states reached again more cheaply (A*)
  bool goal_test_at_generation = false;  ///< satisficing search: stop at the first goal generated
  std::int64_t cost_bound = std::numeric_limits<std::int64_t>::max();  ///< prune states with g >= bound
  const ObjectSymmetry* symmetry = nullptr;  ///< store states in canonical form under these object swaps
  /// A third open list, type-based exploration (type_buckets.hpp) over (first key, g), taking every third pop
  /// (greedy search only: not with `reopen`).
  bool type_based = false;
};

class BestFirstSearch : public SearchBase {
 public:
  BestFirstSearch(const CompiledTask& task, const SuccessorGenerator& generator, const SearchOptions& options,
                  LimitGuard& guard, NodeEvaluator& evaluator, BestFirstConfig config);
  Outcome run();

 private:
  // Eager search: one entry per state (begin == end). Lazy search: one entry per expanded state and list, for
  // its successors by the operators ops_[begin, end), all with the parent's key; a pop takes the first and puts
  // the rest back with the same key and sequence number (the order of one entry per successor, at 4 bytes per
  // successor). The lazy root is an entry without operators.
  struct Entry {
    Key key;
    std::uint64_t sequence;  // FIFO among equal keys: deterministic, and breadth-first on plateaus
    StateId state;           // eager: the state; lazy: the parent
    std::uint32_t begin, end;
    bool operator>(const Entry& other) const { return key != other.key ? key > other.key : sequence > other.sequence; }
  };
  using Queue = std::priority_queue<Entry, std::vector<Entry>, std::greater<>>;
  Outcome run_eager();
  Outcome run_lazy();
  /// The next entry; `op` is the operator to apply to its state (lazy search), or no_operator for the state itself.
  bool pop(Entry& entry, std::uint32_t& op);
  /// Eager search: queues `entry`, a state of path cost g.
  void push(const Entry& entry, bool preferred, std::int64_t g);
  /// Lazy search: queues the successors of `state` by applicable_, keyed by its `key`.
  void push_successors(StateId state, const Key& key);
  [[nodiscard]] std::size_t memory_bytes() const;
  Outcome solved(StateId goal);
  Outcome exhausted() const;
  static Outcome time_limit();

  NodeEvaluator& evaluator_;
  BestFirstConfig config_;
  Queue open_, preferred_open_;
  // The type-based list holds what a pop needs (not the whole entry: it is for every successor, and lazy search
  // on large tasks has tens of millions of them).
  struct TypedEntry {
    std::int64_t key0;
    StateId state;
    std::uint32_t op;  // lazy: the operator to apply to state
  };
  static constexpr std::uint32_t no_operator = 0xFFFFFFFFU;
  TypeBuckets<TypedEntry> typed_open_;
  std::uint64_t typed_turns_ = 0;
  std::uint64_t sequence_ = 0;
  std::uint64_t turns_ = 0;
  int preferred_priority_ = 0;  // > 0: take from the preferred queue (boosted after progress)
  std::int64_t best_key0_ = std::numeric_limits<std::int64_t>::max();
  std::vector<std::uint8_t> closed_;
  std::vector<bool> preferred_mask_;
  std::vector<std::uint32_t> ops_;  // lazy search: the operator lists of the entries
  std::uint64_t bound_pruned_ = 0;
};

}  // namespace artiplan::search::detail
