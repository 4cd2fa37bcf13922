#pragma once
// The landmark-count heuristic of LAMA (Richter and Westphal, JAIR 2010) over packed states. Each state carries
// the set of landmarks accepted on the path that reached it: the parent's, plus every landmark true in the state
// whose predecessors (in every ordering) were accepted in the parent; a disjunctive landmark is true when one of
// its facts is. The estimate counts (or, with costs, sums the cheapest achiever cost of) the landmarks not yet
// accepted plus those required again: accepted, false now, and a goal or greedy-necessarily ordered before a
// landmark not yet accepted. It is not admissible.

#include <cstdint>
#include <span>
#include <vector>

#include "search/compiled_task.hpp"
#include "search/landmarks/landmark_graph.hpp"

namespace artiplan::search::landmarks {

using detail::Word;

class LandmarkCount {
 public:
  LandmarkCount(const detail::CompiledTask& task, const LandmarkGraph& graph, bool unit_costs);

  /// Words of one accepted-landmarks set.
  [[nodiscard]] std::uint32_t words() const { return words_; }
  /// The accepted set of the initial state: its true landmarks that have no predecessor.
  void initial(const Word* state, std::uint64_t* accepted) const;
  /// The accepted set of `state` reached from a parent with accepted set `parent` (`out` must not alias it).
  void progress(const std::uint64_t* parent, const Word* state, std::uint64_t* out) const;
  /// The estimate, or Heuristic::dead_end when a goal is false and has no achiever at all.
  [[nodiscard]] std::int64_t evaluate(const Word* state, const std::uint64_t* accepted);
  /// Applicable operators (of `applicable`) that achieve a needed landmark whose predecessors are all accepted,
  /// after the last evaluate() of this state.
  void preferred(const Word* state, std::span<const std::uint32_t> applicable, std::vector<std::uint32_t>& out);

  [[nodiscard]] std::size_t size() const { return graph_.size(); }

 private:
  // A landmark holds when one of its facts does.
  [[nodiscard]] bool holds(const Word* state, std::uint32_t landmark) const {
    for (std::uint32_t k = begin_[landmark]; k < begin_[landmark + 1]; ++k)
      if (task_.layout.get(state, var_[k]) == value_[k]) return true;
    return false;
  }
  [[nodiscard]] bool literal_holds(const Word* state, const task::Literal& l) const;
  static bool test(const std::uint64_t* set, std::uint32_t i) { return (set[i >> 6] >> (i & 63)) & 1U; }

  const detail::CompiledTask& task_;
  const LandmarkGraph& graph_;
  bool unit_costs_;
  std::uint32_t words_;
  // Landmark i's facts: (var_[k], value_[k]) for k in [begin_[i], begin_[i + 1]).
  std::vector<std::uint32_t> begin_, var_, value_;
  std::vector<std::uint8_t> achievable_;
  std::vector<std::uint8_t> needed_;  // of the last evaluate()
  std::vector<std::uint8_t> applicable_mask_;
  std::vector<std::uint8_t> preferred_mask_;
  const std::uint64_t* last_accepted_ = nullptr;
};

}  // namespace artiplan::search::landmarks
