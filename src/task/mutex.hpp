#pragma once
// Mutex groups by invariant synthesis: candidate invariants are shaped after the lifted predicates
// (Helmert 2009: parts with parameter and counted argument positions, refined by the deletes that balance
// an unbalanced add), and each candidate is proved on the ground operators, where static facts have
// already been evaluated and conditional effects are visible one by one.

#include <cstddef>
#include <string>
#include <vector>

#include "task/ground_task.hpp"

namespace artiplan::task::detail {

struct MutexGroup {
  std::string name;
  std::vector<FactId> facts;
  bool has_none_value = true;  ///< false: exactly one of the facts holds in every reachable state
};

struct MutexStatistics {
  std::size_t candidates = 0;
  std::size_t proven = 0;
};

/// Disjoint groups (each fact in at most one), the biggest first; groups of one fact are left out.
std::vector<MutexGroup> find_mutex_groups(const LiftedTask& lifted, const AtomTable& table, const GroundTask& task,
                                          MutexStatistics* statistics = nullptr);

}  // namespace artiplan::task::detail
