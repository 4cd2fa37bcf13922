#pragma once
// LAMA's search (Richter and Westphal 2010): lazy best-first search over two heuristics, hFF and landmark
// count, each with an open list of all successors and one of the successors reached by preferred operators.
// Pops alternate between the lists by priority; each time a heuristic reaches a new best value, the preferred
// lists get `boost` turns ahead. Greedy (key h) or weighted A* (key g + w·h), optionally bounded by a cost and
// reopening states reached more cheaply.

#include <array>
#include <cstdint>
#include <limits>
#include <queue>
#include <vector>

#include "artiplan/search/heuristic.hpp"
#include "search/engine_base.hpp"
#include "search/landmarks/landmark_count.hpp"
#include "search/type_buckets.hpp"

namespace artiplan::search::detail {

struct LamaConfig {
  double weight = 0;  ///< 0: greedy (key h); otherwise weighted A* (key g + weight·h)
  bool reopen = false;
  bool preferred_operators = true;
  /// The landmark count's preferred operators join hFF's (LAMA 2011); off, hFF's helpful actions alone are
  /// preferred (Fast Downward's `lama` and `lama-first` aliases).
  bool landmark_preferred = true;
  /// A fifth open list, type-based exploration over (hFF, g) (type_buckets.hpp), taking its turns like the others:
  /// where hFF's plateaus hide dead ends (pathways, citycar, cave diving) it reaches other classes of states.
  bool type_based = true;
  std::int64_t boost = 1000;
  std::int64_t cost_bound = std::numeric_limits<std::int64_t>::max();  ///< prune states with g >= bound
};

class LamaSearch : public SearchBase {
 public:
  /// `landmarks` may be null (hFF alone, as lazy greedy search with boosted preferred operators).
  LamaSearch(const CompiledTask& task, const SuccessorGenerator& generator, const SearchOptions& options,
             LimitGuard& guard, Heuristic& ff, landmarks::LandmarkCount* landmarks, LamaConfig config);
  Outcome run();

 private:
  // One entry per expanded state and list: its successors' operators are ops_[begin, end), all with one key.
  // Popping takes the first and puts the rest back with the same key and sequence number, which keeps the
  // order of one entry per successor at a fraction of the memory (4 bytes per successor).
  struct Entry {
    std::int64_t key;
    std::uint64_t sequence;
    StateId parent;
    std::uint32_t begin, end;
    bool operator>(const Entry& other) const { return key != other.key ? key > other.key : sequence > other.sequence; }
  };
  using Queue = std::priority_queue<Entry, std::vector<Entry>, std::greater<>>;

  /// The next (parent, operator) pair to generate.
  bool pop(StateId& parent, std::uint32_t& op);
  [[nodiscard]] std::int64_t key(std::int64_t g, std::int64_t h) const;
  /// Evaluates `state` with both heuristics; false for a dead end or an interrupted evaluation.
  bool evaluate(StateId state);
  void expand(StateId state);
  std::uint64_t* accepted(StateId state) { return accepted_.data() + static_cast<std::size_t>(state) * lm_words_; }
  void grow_accepted();
  [[nodiscard]] std::size_t memory_bytes() const;

  Heuristic& ff_;
  landmarks::LandmarkCount* lm_;
  LamaConfig config_;
  std::uint32_t lm_words_;
  std::array<Queue, 4> queues_;  // ff, ff preferred, landmarks, landmarks preferred
  struct Successor {
    StateId parent;
    std::uint32_t op;
  };
  TypeBuckets<Successor> typed_;            // the fifth list (config_.type_based)
  std::array<std::int64_t, 5> priority_{};  // the four queues, then typed_
  std::size_t num_queues_;
  std::uint64_t sequence_ = 0;
  std::int64_t h_ff_ = 0, h_lm_ = 0;
  std::int64_t best_ff_ = std::numeric_limits<std::int64_t>::max();
  std::int64_t best_lm_ = std::numeric_limits<std::int64_t>::max();
  std::vector<std::uint32_t> ops_;  // operator lists of the entries
  std::vector<std::uint64_t> accepted_;
  std::vector<std::uint64_t> scratch_accepted_;
  std::vector<std::uint8_t> closed_;
  std::vector<std::uint32_t> preferred_;
  std::vector<std::uint32_t> lm_preferred_;
  std::vector<std::uint8_t> preferred_mask_;
  std::uint64_t bound_pruned_ = 0;
};

}  // namespace artiplan::search::detail
