#pragma once
// Constructors of the individual heuristics, behind make_heuristic().

#include <memory>

#include "artiplan/search/heuristic.hpp"

namespace artiplan::search::heuristics {

std::unique_ptr<Heuristic> make_blind(const task::Task& task, bool unit_costs);
std::unique_ptr<Heuristic> make_goalcount(const task::Task& task);
std::unique_ptr<Heuristic> make_hmax(const task::Task& task, bool unit_costs);
std::unique_ptr<Heuristic> make_hadd(const task::Task& task, bool unit_costs);
std::unique_ptr<Heuristic> make_ff(const task::Task& task, bool unit_costs);
std::unique_ptr<Heuristic> make_lmcut(const task::Task& task, bool unit_costs);

}  // namespace artiplan::search::heuristics
