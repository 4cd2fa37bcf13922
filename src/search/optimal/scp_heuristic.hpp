#pragma once
// An admissible heuristic for optimal search: pattern databases over goal variables and causally connected
// pairs of variables (see pattern_selection.hpp), made additive by saturated cost partitioning (Seipp and
// Helmert): the projections are visited in an order, each takes only the cost its goal distances need and
// leaves the rest to the next. Two orders (causal-graph sources first, and sinks first) give two additive
// heuristics; the estimate is their maximum. Handles conditional effects (projection.hpp) and action costs.
// Reads only the task's variables, operators and goal, never names.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "artiplan/search/heuristic.hpp"
#include "search/compiled_task.hpp"
#include "search/optimal/pattern_selection.hpp"

namespace artiplan::search::optimal {

struct ScpOptions {
  PatternBudget patterns;
  std::size_t max_transitions = 20'000'000;  ///< abstract transitions held at once while building
};

struct ScpSummary {
  std::size_t patterns = 0;
  std::size_t informative_patterns = 0;  ///< not 0 everywhere in some order (the others are not evaluated)
  std::size_t abstract_states = 0;
  std::size_t transitions = 0;
  std::size_t orders = 0;
  bool complete = true;  ///< false: a budget cut the pattern collection short
  double build_seconds = 0;
  [[nodiscard]] std::string describe() const;
};

class ScpHeuristic final : public Heuristic {
 public:
  /// Over a task compiled elsewhere (must outlive the heuristic).
  ScpHeuristic(const detail::CompiledTask& task, bool unit_costs, ScpOptions options = {});
  /// Compiles its own copy of `task` (which must outlive the heuristic).
  ScpHeuristic(const task::Task& task, bool unit_costs, ScpOptions options = {});

  /// Builds the projections and cost partitions (evaluate() does it on first use). Returns false when the
  /// interrupt stopped it; it can then be called again.
  bool build();
  std::int64_t evaluate(std::span<const task::FactId> true_facts) override;
  /// The estimate for a state given as one value per task variable (after build()).
  std::int64_t evaluate_values(const std::vector<std::uint32_t>& values) const;
  [[nodiscard]] bool admissible() const override { return true; }
  [[nodiscard]] const ScpSummary& summary() const { return summary_; }
  [[nodiscard]] std::size_t memory_bytes() const;

 private:
  std::unique_ptr<detail::CompiledTask> owned_;
  const detail::CompiledTask& task_;
  bool unit_costs_;
  ScpOptions options_;
  bool built_ = false;
  ScpSummary summary_;
  // Per pattern: its variables and their multipliers; per order, every pattern's distance table, flat.
  struct Lookup {
    std::vector<std::uint32_t> vars, multipliers;
    std::size_t offset = 0;  // into each order's table
  };
  std::vector<Lookup> lookups_;
  std::vector<std::vector<std::int64_t>> tables_;  // per order
  std::vector<std::uint32_t> values_;
};

}  // namespace artiplan::search::optimal
