#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "artiplan/perception/perceive.hpp"

namespace artiplan::perception {
namespace {

int steps_per_turn(int granularity_deg) {
  if (granularity_deg <= 0 || 360 % granularity_deg != 0)
    throw std::invalid_argument("granularity " + std::to_string(granularity_deg) + " is not a positive divisor of 360");
  return 360 / granularity_deg;
}

int wrap_steps(long long steps, int turn) {
  return static_cast<int>(((steps % turn) + turn) % turn);
}

}  // namespace

double PerceptionOptions::tolerance_deg() const {
  if (angle_tolerance_deg > 0) return angle_tolerance_deg;
  return std::min(granularity_deg / 4.0, 10.0);
}

Discretised discretise(const std::vector<double>& angles_deg, int granularity_deg) {
  const int turn = steps_per_turn(granularity_deg);
  Discretised result;
  result.steps.reserve(angles_deg.size());
  result.deviation_deg.reserve(angles_deg.size());
  for (double angle : angles_deg) {
    const double nearest = std::round(angle / granularity_deg);
    double deviation = angle - nearest * granularity_deg;
    deviation = std::remainder(deviation, 360.0);
    result.steps.push_back(wrap_steps(static_cast<long long>(nearest), turn));
    result.deviation_deg.push_back(deviation);
  }
  return result;
}

std::vector<int> absolute_steps_from_relative(const std::vector<int>& relative_steps, int granularity_deg) {
  const int turn = steps_per_turn(granularity_deg);
  std::vector<int> absolute;
  absolute.reserve(relative_steps.size());
  long long sum = 0;
  for (int step : relative_steps) {
    sum = wrap_steps(sum + step, turn);
    absolute.push_back(static_cast<int>(sum));
  }
  return absolute;
}

std::vector<int> relative_steps_from_absolute(const std::vector<int>& absolute_steps, int granularity_deg) {
  const int turn = steps_per_turn(granularity_deg);
  std::vector<int> relative;
  relative.reserve(absolute_steps.size());
  long long previous = 0;
  for (int step : absolute_steps) {
    relative.push_back(wrap_steps(static_cast<long long>(step) - previous, turn));
    previous = step;
  }
  return relative;
}

}  // namespace artiplan::perception
