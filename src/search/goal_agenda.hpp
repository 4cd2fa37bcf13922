#pragma once
// A goal agenda: the goal split into stages that a search can take one after the other. Two analyses, both on
// the ground task's structure only (not on names or on the order in which the encoding lists things):
//
// - Reasonable orderings (after Koehler & Hoffmann): goal B comes before goal A when every operator that can
//   achieve B would destroy A if A held (it deletes A, or needs A false); levels of the ordering's strongly
//   connected components are the stages.
// - Non-disturbing orderings, from what operators move: the goals are placed from the last stage backwards; a
//   goal can go into a stage when one of its achievers moves no goal variable but its own and those of later
//   stages. Achieving the goals stage by stage with such operators never undoes an earlier stage. This finds the
//   base-to-tip order of the conditional articulated model whichever side of a joint an encoding turns, and
//   whichever way round it lists the joints an operator moves.
//
// `run_agenda` (engines.hpp) searches stage by stage: breadth-first within each stage, over the operators that
// can matter to it and move no goal of an earlier stage, so each stage's sub-plan is optimal for that stage; it
// falls back to a best-first search over the agenda when a stage is not solved that way.

#include <cstdint>
#include <vector>

#include "search/compiled_task.hpp"

namespace artiplan::search::detail {

/// The stages: stage i lists the goal conditions added at step i (every stage is non-empty; their union is
/// the goal). Of the two analyses, the one that splits the goal into more stages (reasonable orderings on a
/// tie); one stage when neither finds an order (or the analyses went over their work budget).
std::vector<std::vector<Condition>> goal_agenda(const CompiledTask& task, std::uint64_t work_budget = 50'000'000);

/// The non-disturbing orderings alone (see above).
std::vector<std::vector<Condition>> non_disturbing_agenda(const CompiledTask& task,
                                                          std::uint64_t work_budget = 50'000'000);

/// Per operator, the variables it can change (sorted): unconditional effects, shifts, conditional effects.
struct MovedVariables {
  std::vector<std::uint32_t> begin;  // operator o's variables are vars[begin[o] .. begin[o+1])
  std::vector<std::uint32_t> vars;
};
MovedVariables moved_variables(const CompiledTask& task);

}  // namespace artiplan::search::detail
