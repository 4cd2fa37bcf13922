#include "search/search_context.hpp"

#include "search/goal_agenda.hpp"
#include "search/heuristics/factories.hpp"

namespace artiplan::search::detail {

const std::vector<std::vector<Condition>>& SearchContext::goal_agenda() {
  if (!agenda_) agenda_ = detail::goal_agenda(task);
  return *agenda_;
}

// A stage may be paused while it builds the graph (its stop function is where turns are taken) and another stage
// may build it meanwhile: the first graph finished is kept, so that references handed out stay valid.
const landmarks::LandmarkGraph& SearchContext::landmark_graph(const std::function<bool()>& stop) {
  if (graph_) return *graph_;
  auto built = std::make_unique<landmarks::LandmarkGraph>(task.task, !task.task.has_action_costs(), stop);
  if (!graph_) graph_ = std::move(built);
  return *graph_;
}

const ObjectSymmetry& SearchContext::object_symmetry() {
  if (!symmetry_) symmetry_ = std::make_unique<ObjectSymmetry>(task);
  return *symmetry_;
}

std::unique_ptr<Heuristic> SearchContext::ff(bool unit_costs) {
  std::shared_ptr<const heuristics::RelaxedTask>& relaxed = relaxed_[unit_costs ? 1 : 0];
  if (!relaxed)
    relaxed = std::make_shared<const heuristics::RelaxedTask>(task.task, unit_costs, /*share_effects=*/true);
  return heuristics::make_ff(relaxed);
}

}  // namespace artiplan::search::detail
