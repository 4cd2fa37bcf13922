#pragma once
// Wall-clock time for the robot module's budgets and reports.
#include <chrono>

namespace artiplan::robot::detail {

using Clock = std::chrono::steady_clock;

/// Seconds elapsed since `start`.
inline double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace artiplan::robot::detail
