#pragma once
// Which projections to build, from the task's causal graph only: every goal variable alone, and every pair of
// variables joined by a causal-graph arc with at least one goal variable, closest pairs in causal-graph order
// first, until a budget of abstract states and transitions is used up.

#include <cstdint>
#include <functional>
#include <vector>

#include "search/compiled_task.hpp"

namespace artiplan::search::optimal {

/// The causal graph of the non-derived variables: `arc(u, v)` when some operator reads u (precondition or
/// effect condition) and writes v, or writes both; `rank` orders the variables so that the strongly connected
/// components of the read-to-write arcs come sources first (ties by variable id).
class CausalGraph {
 public:
  /// Returns false from `stop` to keep going; building stops early (incomplete) once it returns true.
  CausalGraph(const detail::CompiledTask& task, const std::function<bool()>& stop);
  [[nodiscard]] bool complete() const { return complete_; }
  [[nodiscard]] bool connected(std::uint32_t u, std::uint32_t v) const { return dense_ && adjacent_[u * n_ + v]; }
  [[nodiscard]] const std::vector<std::uint32_t>& rank() const { return rank_; }

 private:
  std::size_t n_;
  bool dense_;
  bool complete_ = true;
  std::vector<bool> adjacent_;  // symmetric, n x n (only when n is small enough to hold it)
  std::vector<std::uint32_t> rank_;
};

struct PatternBudget {
  std::size_t max_pattern_states = 1U << 14;  ///< abstract states of one projection
  std::size_t max_total_states = 1U << 21;    ///< over all projections
};

/// Goal-variable singletons and causally connected pairs (see the file comment), within `budget`.
std::vector<std::vector<std::uint32_t>> select_patterns(const detail::CompiledTask& task, const CausalGraph& graph,
                                                        const PatternBudget& budget);

/// The order in which saturated cost partitioning visits the patterns: by the highest rank of their
/// variables, then the tightest (highest lowest rank) first. Patterns near the causal-graph sources come first,
/// so that they take the cost of the operators that only they can see.
std::vector<std::size_t> order_by_rank(const std::vector<std::vector<std::uint32_t>>& patterns,
                                       const std::vector<std::uint32_t>& rank);

}  // namespace artiplan::search::optimal
