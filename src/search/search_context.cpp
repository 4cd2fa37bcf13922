#include "search/search_context.hpp"

#include "search/goal_agenda.hpp"

namespace artiplan::search::detail {

const std::vector<std::vector<Condition>>& SearchContext::goal_agenda() {
  if (!agenda_) agenda_ = detail::goal_agenda(task);
  return *agenda_;
}

const landmarks::LandmarkGraph& SearchContext::landmark_graph(const std::function<bool()>& stop) {
  if (!graph_) graph_ = std::make_unique<landmarks::LandmarkGraph>(task.task, !task.task.has_action_costs(), stop);
  return *graph_;
}

}  // namespace artiplan::search::detail
