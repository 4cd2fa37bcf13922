#pragma once
// Constructors of the individual heuristics, behind make_heuristic().

#include <memory>

#include "artiplan/search/heuristic.hpp"
#include "search/heuristics/relaxed_task.hpp"

namespace artiplan::search::heuristics {

std::unique_ptr<Heuristic> make_blind(const task::Task& task, bool unit_costs);
std::unique_ptr<Heuristic> make_goalcount(const task::Task& task);
std::unique_ptr<Heuristic> make_hmax(const task::Task& task, bool unit_costs);
std::unique_ptr<Heuristic> make_hadd(const task::Task& task, bool unit_costs);
std::unique_ptr<Heuristic> make_ff(const task::Task& task, bool unit_costs);
/// hFF on a relaxed task built with share_effects = true, shared with other heuristics.
std::unique_ptr<Heuristic> make_ff(std::shared_ptr<const RelaxedTask> relaxed);
std::unique_ptr<Heuristic> make_lmcut(const task::Task& task, bool unit_costs);

}  // namespace artiplan::search::heuristics
