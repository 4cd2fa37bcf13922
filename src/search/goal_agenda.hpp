#pragma once
// A goal agenda (after Koehler & Hoffmann's "reasonable orderings" of goals): goal B is ordered before goal A
// when every operator that can achieve B would destroy A if A held (it deletes A, or needs A false). The
// orderings, grouped into levels by their strongly connected components, split the goal into stages that a
// search can take one after the other. In the conditional articulated model the orientation of link i
// must come before that of link i+1 (turning joint i turns every link after it), and the agenda finds that
// order by itself.

#include <cstdint>
#include <vector>

#include "search/compiled_task.hpp"

namespace artiplan::search::detail {

/// The stages: stage i lists the goal conditions added at step i (every stage is non-empty; their union is
/// the goal). One stage when no ordering was found (or the analysis went over its work budget).
std::vector<std::vector<Condition>> goal_agenda(const CompiledTask& task, std::uint64_t work_budget = 50'000'000);

}  // namespace artiplan::search::detail
