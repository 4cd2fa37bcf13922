#pragma once
// The keys that turn the one best-first loop into different engines.

#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "artiplan/search/heuristic.hpp"
#include "search/best_first.hpp"
#include "search/novelty.hpp"

namespace artiplan::search::detail {

/// Greedy best-first: key (h); preferred operators from the heuristic.
class GreedyEvaluator final : public NodeEvaluator {
 public:
  GreedyEvaluator(const CompiledTask& task, Heuristic& heuristic) : task_(task), heuristic_(heuristic) {}
  bool evaluate(const Word* state, const Word* parent, std::int64_t g, Key& key) override;
  [[nodiscard]] std::span<const std::uint32_t> preferred() const override { return heuristic_.preferred_operators(); }

 private:
  const CompiledTask& task_;
  Heuristic& heuristic_;
  std::vector<task::FactId> facts_;
};

/// A* and weighted A*: key (g + w·h, h); the loop appends g.
class AStarEvaluator final : public NodeEvaluator {
 public:
  /// With an admissible heuristic and weight 1, `prune_at` drops states whose f = g + h reaches it: no plan
  /// through them is cheaper than the bound.
  AStarEvaluator(const CompiledTask& task, Heuristic& heuristic, double weight,
                 std::int64_t prune_at = std::numeric_limits<std::int64_t>::max())
      : task_(task), heuristic_(heuristic), weight_(weight), prune_at_(prune_at) {}
  bool evaluate(const Word* state, const Word* parent, std::int64_t g, Key& key) override;

 private:
  const CompiledTask& task_;
  Heuristic& heuristic_;
  double weight_;
  std::int64_t prune_at_;
  std::vector<task::FactId> facts_;
};

/// BFWS(f5)-style: key (novelty, #g) with novelty counted per partition (#g, #r), where #r is how many facts
/// of the initial state's relaxed plan hold (when a relaxed-plan heuristic is available).
class WidthEvaluator final : public NodeEvaluator {
 public:
  WidthEvaluator(const CompiledTask& task, int width, std::vector<Assignment> relaxed_plan_atoms);
  bool evaluate(const Word* state, const Word* parent, std::int64_t g, Key& key) override;
  [[nodiscard]] std::size_t memory_bytes() const override { return novelty_.memory_bytes(); }

 private:
  // The novelty partition: unmet goals (high 32 bits), and atoms of the initial state's relaxed plan that hold.
  [[nodiscard]] std::uint64_t partition(const Word* state) const;

  const CompiledTask& task_;
  NoveltyTable novelty_;
  std::vector<Assignment> relaxed_plan_atoms_;
  std::vector<std::uint32_t> changed_;  // scratch: the variables a state changed from its parent
};

/// Goal agenda: key (stages left, novelty within the progress partition, #g of the goal). The first stage
/// not yet complete defines the progress; novelty is counted per (progress, unmet goals of the next stage),
/// so each stage is explored breadth-first among novel states, and reaching the next stage jumps ahead.
class AgendaEvaluator final : public NodeEvaluator {
 public:
  AgendaEvaluator(const CompiledTask& task, std::vector<std::vector<Condition>> stages, int width);
  bool evaluate(const Word* state, const Word* parent, std::int64_t g, Key& key) override;
  [[nodiscard]] std::size_t memory_bytes() const override { return novelty_.memory_bytes(); }

 private:
  const CompiledTask& task_;
  std::vector<std::vector<Condition>> stages_;
  NoveltyTable novelty_;
};

/// The atoms of the relaxed plan from the initial state (empty when no heuristic provides one).
std::vector<Assignment> initial_relaxed_plan_atoms(const CompiledTask& task, Heuristic* heuristic);

}  // namespace artiplan::search::detail
