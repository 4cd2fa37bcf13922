#pragma once
// The projection of a compiled task onto a pattern (a few variables): its abstract states, goal states and
// transitions, with operators that induce the same transitions grouped into one label. Conditional effects
// are projected too: an effect whose condition reads only pattern variables fires exactly as in the task;
// one whose condition also reads other variables may or may not fire, and both outcomes become transitions.
// Every task transition s -o-> t thus has the abstract transition a(s) -o-> a(t), which is what an
// admissible abstraction heuristic (and saturated cost partitioning over several of them) needs.

#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "search/compiled_task.hpp"

namespace artiplan::search::optimal {

/// For each variable, the operators that can change it (built once, shared by every projection).
struct EffectIndex {
  explicit EffectIndex(const detail::CompiledTask& task);
  std::vector<std::vector<std::uint32_t>> writers;  ///< per variable, operator ids, ascending
  std::vector<bool> shifts_sorted;                  ///< per operator: its shifts are in variable order
};

class Projection {
 public:
  /// `pattern`: distinct, non-derived variables. Throws nothing; the number of abstract states is the product of
  /// the pattern variables' domain sizes (the caller bounds it).
  Projection(const detail::CompiledTask& task, const EffectIndex& index, std::vector<std::uint32_t> pattern);

  [[nodiscard]] const std::vector<std::uint32_t>& pattern() const { return pattern_; }
  [[nodiscard]] std::uint32_t num_states() const { return num_states_; }
  [[nodiscard]] std::uint32_t num_labels() const { return static_cast<std::uint32_t>(label_ops_begin_.size() - 1); }
  [[nodiscard]] std::size_t num_transitions() const { return sources_.size(); }
  /// The abstract state of a task state given as one value per task variable.
  [[nodiscard]] std::uint32_t abstract_state(const std::vector<std::uint32_t>& values) const {
    std::uint32_t index = 0;
    for (std::size_t i = 0; i < pattern_.size(); ++i) index += values[pattern_[i]] * multiplier_[i];
    return index;
  }

  /// Goal distances under per-label costs (cost of a label = the cheapest of its operators); `infinity` for
  /// abstract states from which no goal state is reachable.
  static constexpr std::int64_t infinity = std::numeric_limits<std::int64_t>::max();
  [[nodiscard]] std::vector<std::int64_t> distances(const std::vector<std::int64_t>& operator_cost) const;
  /// Subtracts from `remaining` (per operator) the saturated cost of every label under the distances `h`: the
  /// least cost that keeps every distance, max over its transitions of h(source) - h(target), at least 0.
  /// Operators outside every label change no pattern variable and keep their cost.
  void subtract_saturated_costs(const std::vector<std::int64_t>& h, std::vector<std::int64_t>& remaining) const;
  [[nodiscard]] std::size_t memory_bytes() const;

 private:
  std::vector<std::uint32_t> pattern_;
  std::vector<std::uint32_t> multiplier_;
  std::uint32_t num_states_ = 1;
  std::vector<std::uint32_t> goal_states_;
  // Labels: their operators (CSR).
  std::vector<std::uint32_t> label_ops_begin_{0};
  std::vector<std::uint32_t> label_ops_;
  // Transitions sorted by target (for the backward Dijkstra): target_begin_[t] .. target_begin_[t+1].
  std::vector<std::uint32_t> target_begin_;
  std::vector<std::uint32_t> sources_;
  std::vector<std::uint32_t> labels_;
};

}  // namespace artiplan::search::optimal
