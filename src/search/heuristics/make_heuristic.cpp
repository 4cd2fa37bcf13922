// The heuristic registry behind make_heuristic(): names and constructors.

#include "search/heuristics/factories.hpp"
#include "search/optimal/scp_heuristic.hpp"

namespace artiplan::search {

std::unique_ptr<Heuristic> make_heuristic(const std::string& name, const task::Task& task, bool unit_costs) {
  if (name == "ff") return heuristics::make_ff(task, unit_costs);
  if (name == "add") return heuristics::make_hadd(task, unit_costs);
  if (name == "max") return heuristics::make_hmax(task, unit_costs);
  if (name == "lmcut") return heuristics::make_lmcut(task, unit_costs);
  if (name == "goalcount") return heuristics::make_goalcount(task);
  if (name == "scp") return std::make_unique<optimal::ScpHeuristic>(task, unit_costs);
  if (name == "blind") return heuristics::make_blind(task, unit_costs);
  return nullptr;
}

std::vector<std::string> heuristic_names() {
  return {"ff", "add", "max", "lmcut", "goalcount", "blind", "scp"};
}

}  // namespace artiplan::search
