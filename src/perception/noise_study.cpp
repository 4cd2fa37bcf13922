#include "artiplan/perception/noise_study.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "artiplan/articulated/object.hpp"
#include "artiplan/perception/perceive.hpp"

namespace artiplan::perception {
namespace {

// Box–Muller on mt19937_64 (fixed by the standard), so a seed gives the same study everywhere.
class Normal {
 public:
  explicit Normal(std::uint64_t seed) : engine_(seed) {}
  double operator()() {
    const double u1 = (static_cast<double>(engine_() >> 11) + 1.0) / 9007199254740993.0;
    const double u2 = static_cast<double>(engine_() >> 11) / 9007199254740992.0;
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2 * std::numbers::pi * u2);
  }
  std::uint64_t raw() { return engine_(); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace

ReadingErrorRates reading_error_rates(std::size_t links, int granularity_deg, double sigma_deg, int trials,
                                      std::uint64_t seed) {
  if (links == 0 || trials <= 0) throw std::invalid_argument("the study needs links and trials");
  if (granularity_deg <= 0 || 360 % granularity_deg != 0) throw std::invalid_argument("granularity must divide 360");
  const int turn = 360 / granularity_deg;
  Normal noise(seed);
  int wrong_conditional = 0, wrong_basic = 0, wrong_forward = 0;
  std::vector<int> truth(links);
  std::vector<double> seen_absolute(links), sensed_joints(links), forward(links);
  for (int t = 0; t < trials; ++t) {
    for (std::size_t i = 0; i < links; ++i) truth[i] = static_cast<int>(noise.raw() % static_cast<std::uint64_t>(turn));
    const std::vector<int> true_relative = relative_steps_from_absolute(truth, granularity_deg);
    for (std::size_t i = 0; i < links; ++i) {
      seen_absolute[i] = truth[i] * granularity_deg + sigma_deg * noise();
      sensed_joints[i] = true_relative[i] * granularity_deg + sigma_deg * noise();
    }
    if (discretise(seen_absolute, granularity_deg).steps != truth) ++wrong_conditional;
    const std::vector<double> joints_from_tags = articulated::to_relative(seen_absolute);
    if (discretise(joints_from_tags, granularity_deg).steps != true_relative) ++wrong_basic;
    double sum = 0;
    for (std::size_t i = 0; i < links; ++i) forward[i] = (sum += sensed_joints[i]);
    if (discretise(forward, granularity_deg).steps != truth) ++wrong_forward;
  }
  const double n = trials;
  return {wrong_conditional / n, wrong_basic / n, wrong_forward / n};
}

}  // namespace artiplan::perception
