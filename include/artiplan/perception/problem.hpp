#pragma once
// The perceived configuration as a PDDL problem of either articulated model (via articulated::encode_problem).

#include <string>
#include <vector>

#include "artiplan/articulated/encoding.hpp"
#include "artiplan/perception/perceive.hpp"

namespace artiplan::perception {

/// Goal orientations given as absolute angles (degrees, one per link) in steps of δ; throws std::invalid_argument
/// naming the link whose angle is not a multiple of δ, or when the count is wrong.
std::vector<int> goal_steps_from_angles(const std::vector<double>& absolute_deg, std::size_t links,
                                        int granularity_deg);

/// The problem whose initial state is the perceived configuration (in the chosen model's reading) and whose goal is
/// `goal_absolute_steps`; the header comment records the link table.
articulated::ProblemSpec problem_spec(const Perception& initial, const std::vector<int>& goal_absolute_steps,
                                      const std::string& name);
std::string perceived_problem(const Perception& initial, const std::vector<int>& goal_absolute_steps,
                              const std::string& name);

}  // namespace artiplan::perception
