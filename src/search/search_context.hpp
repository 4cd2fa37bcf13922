#pragma once
// What one solve() call builds once and every engine, heuristic and portfolio stage shares: the compiled task,
// the successor generator, and, built on first use, the goal agenda and the landmark graph. Everything it hands
// out is read-only after construction, so stages that take turns can share it.

#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "artiplan/search/heuristic.hpp"
#include "search/compiled_task.hpp"
#include "search/heuristics/relaxed_task.hpp"
#include "search/landmarks/landmark_graph.hpp"
#include "search/object_symmetry.hpp"
#include "search/successor_generator.hpp"

namespace artiplan::search::detail {

class SearchContext {
 public:
  SearchContext(const CompiledTask& task, const SuccessorGenerator& generator) : task(task), generator(generator) {}

  const CompiledTask& task;
  const SuccessorGenerator& generator;

  /// The goal agenda (goal_agenda.hpp), computed on the first call.
  const std::vector<std::vector<Condition>>& goal_agenda();
  /// The landmark graph (unit costs for its cheapest-achiever figures are not used: both are stored), built
  /// on the first call; `stop` may cut the generation short (the graph then holds what was found).
  const landmarks::LandmarkGraph& landmark_graph(const std::function<bool()>& stop);
  /// A new hFF over the relaxed task (effects shared, see relaxed_task.hpp) that every hFF of this solve() call
  /// reads; one per cost model, built on first use. Each caller gets its own heuristic object (its scratch).
  std::unique_ptr<Heuristic> ff(bool unit_costs);
  /// The interchangeable objects of the task (object_symmetry.hpp), found on the first call.
  const ObjectSymmetry& object_symmetry();
  [[nodiscard]] std::size_t memory_bytes() const { return graph_ ? graph_->memory_bytes() : 0; }

 private:
  std::optional<std::vector<std::vector<Condition>>> agenda_;
  std::unique_ptr<landmarks::LandmarkGraph> graph_;
  std::unique_ptr<ObjectSymmetry> symmetry_;
  std::shared_ptr<const heuristics::RelaxedTask> relaxed_[2];  // by unit_costs
};

}  // namespace artiplan::search::detail
