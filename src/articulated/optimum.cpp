#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "artiplan/articulated/decoding.hpp"

namespace artiplan::articulated {

std::size_t optimal_plan_length(const std::vector<double>& initial_absolute, const std::vector<double>& goal_absolute,
                                int granularity_deg) {
  const int per_turn = steps_per_turn(granularity_deg);
  if (initial_absolute.size() != goal_absolute.size())
    throw std::invalid_argument("initial configuration has " + std::to_string(initial_absolute.size()) +
                                " orientations, goal has " + std::to_string(goal_absolute.size()));
  // Every rotation changes exactly one joint's relative angle by one step (in both models), and the joints are
  // independent, so the optimum is the per-joint circular distance, summed.
  const std::vector<double> initial = to_relative(initial_absolute);
  const std::vector<double> goal = to_relative(goal_absolute);
  std::size_t total = 0;
  for (std::size_t i = 0; i < initial.size(); ++i) {
    const double steps = normalize_degrees(goal[i] - initial[i]) / granularity_deg;
    const double rounded = std::round(steps);
    if (std::fabs(steps - rounded) > 1e-6)
      throw std::invalid_argument("joint j" + std::to_string(i + 1) + " must turn by " +
                                  std::to_string(steps * granularity_deg) + " deg, not a multiple of " +
                                  std::to_string(granularity_deg));
    const int forward = static_cast<int>(rounded) % per_turn;
    total += static_cast<std::size_t>(std::min(forward, per_turn - forward));
  }
  return total;
}

}  // namespace artiplan::articulated
