#pragma once
// The paper's argument for absolute orientations, measured: with Gaussian noise on each perceived orientation, how
// often the configuration read in each model is wrong (Capitanelli et al. 2017, Sec. 1 and 4).

#include <cstddef>
#include <cstdint>

namespace artiplan::perception {

/// Fractions of trials whose reading is wrong somewhere.
struct ReadingErrorRates {
  /// Conditional model: each link's absolute orientation comes from its own tag (noise σ) and is discretised.
  double conditional = 0;
  /// Basic model from the same tags: each joint angle is the difference of two tag readings (l0 is exact), then
  /// discretised; wrong when any joint angle is.
  double basic_from_tags = 0;
  /// Basic model with joint angles sensed directly (noise σ each): the robot-centred orientations it needs are
  /// computed forward by summing them, so link k's error has σ·√k; wrong when any link's orientation so computed
  /// falls nearer another multiple of δ.
  double basic_forward = 0;
};

/// Monte Carlo over `trials` configurations (deterministic for a seed). Configurations are uniform on the grid of
/// δ; noise is N(0, σ²) per reading.
ReadingErrorRates reading_error_rates(std::size_t links, int granularity_deg, double sigma_deg, int trials,
                                      std::uint64_t seed);

}  // namespace artiplan::perception
