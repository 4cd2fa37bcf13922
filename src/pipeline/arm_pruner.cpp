// The arm pruner: configurations kept so far, and the rotations between them checked both ways.
#include "artiplan/pipeline/arm_pruner.hpp"

#include <mutex>
#include <set>

#include "artiplan/pipeline/loop.hpp"

namespace artiplan::pipeline {

namespace {

struct PrunerState {
  std::mutex mutex;
  std::set<std::vector<int>> kept, refused;
};

}  // namespace

search::StatePruner arm_pruner(const articulated::Codec::Binding& binding, std::shared_ptr<robot::RotationTest> test,
                               int granularity_deg, const std::vector<int>& initial_steps,
                               std::function<bool(const std::vector<double>& absolute_deg)> accept) {
  auto state = std::make_shared<PrunerState>();
  state->kept.insert(initial_steps);
  const int count = 360 / granularity_deg;
  return [&binding, test = std::move(test), accept = std::move(accept), state, granularity_deg,
          count](const search::StateView& view) {
    const std::vector<double> absolute = binding.absolute_deg(view);
    const std::vector<int> steps = to_steps(absolute, granularity_deg);
    const std::lock_guard<std::mutex> lock(state->mutex);
    if (state->kept.count(steps) != 0) return true;
    if (state->refused.count(steps) != 0) return false;
    bool ok = !accept || accept(absolute);
    const auto degrees = [granularity_deg](const std::vector<int>& configuration) {
      std::vector<double> result;
      for (int k : configuration) result.push_back(static_cast<double>(k * granularity_deg));
      return result;
    };
    for (std::size_t joint = 1; joint <= steps.size() && ok; ++joint)
      for (const int direction : {+1, -1}) {
        // The neighbour from which turning j by `direction` gives this configuration.
        std::vector<int> neighbour = steps;
        for (std::size_t k = joint - 1; k < neighbour.size(); ++k)
          neighbour[k] = ((neighbour[k] - direction) % count + count) % count;
        if (state->kept.count(neighbour) == 0) continue;
        const double angle = granularity_deg;
        if (!(*test)(degrees(neighbour), {joint, direction, angle}) ||
            !(*test)(degrees(steps), {joint, -direction, angle})) {
          ok = false;
          break;
        }
      }
    (ok ? state->kept : state->refused).insert(steps);
    return ok;
  };
}

}  // namespace artiplan::pipeline
