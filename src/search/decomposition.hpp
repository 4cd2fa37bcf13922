#pragma once
// Independent parts: when the variables of a task split into groups that no operator, axiom or goal links,
// each group is a task of its own. Solving them one by one and concatenating the plans gives a plan of the
// whole (an optimal one when each part's plan is optimal, since costs add up and nothing interacts); parts
// with no goal are dropped. The basic articulated model is the extreme case: one part per joint.

#include <functional>
#include <optional>

#include "artiplan/search/search.hpp"

namespace artiplan::search::detail {

using PartSolver = std::function<SearchResult(const task::Task& part, const SearchOptions& options)>;

/// nullopt when the task does not split (then solve it whole); otherwise the combined result.
std::optional<SearchResult> solve_by_parts(const task::Task& task, const SearchOptions& options,
                                           const PartSolver& solve_part);

}  // namespace artiplan::search::detail
