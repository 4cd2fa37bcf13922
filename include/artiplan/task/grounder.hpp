#pragma once
// From the lifted AST to a grounded Task: normalise, ground by relaxed reachability, find mutex groups.
// (Interface agreed between modules; the task module may add to it but not change what is here.)

#include <cstddef>

#include "artiplan/pddl/ast.hpp"
#include "artiplan/task/task.hpp"

namespace artiplan::task {

struct GroundingOptions {
  bool find_mutex_groups = true;  ///< off: every fact is a binary variable
};

struct GroundingStatistics {
  double normalize_seconds = 0;
  double ground_seconds = 0;
  double mutex_seconds = 0;
  double total_seconds = 0;
  std::size_t relaxed_reachable_facts = 0;   ///< before static facts are removed
  std::size_t static_facts = 0;              ///< true static facts, evaluated away
  std::size_t pruned_operators = 0;          ///< operators dropped as never applicable
  std::size_t mutex_groups = 0;              ///< variables with more than one fact
};

/// Grounds a (checked) domain and problem. Throws pddl::PddlError for input the grounder refuses (with the
/// location of the construct), std::length_error when the task exceeds 32-bit ids.
Task ground(const pddl::Domain& domain, const pddl::Problem& problem, const GroundingOptions& options = {},
            GroundingStatistics* statistics = nullptr);

}  // namespace artiplan::task
