#pragma once
// Random articulated-object problems for benchmarks and tests, reproducible from a seed on every platform.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "artiplan/articulated/encoding.hpp"
#include "artiplan/articulated/variants.hpp"

namespace artiplan::articulated {

enum class InitialShape { straight, random };
enum class Distribution { uniform, normal };

struct GeneratorOptions {
  Model model = Model::basic;
  std::size_t joints = 3;
  int granularity_deg = 90;
  std::uint64_t seed = 1;
  InitialShape initial = InitialShape::straight;
  Distribution distribution = Distribution::normal;
  /// Standard deviation of the normal distribution of each link's orientation, degrees (centred on 0, the
  /// hidden link's direction, and wrapped round the circle).
  double sigma_deg = 90;
  /// Set: write the problem in this encoding of the conditional model (variants.hpp) instead of `model`'s.
  std::optional<Variant> variant = std::nullopt;
};

/// The problem spec: orientations drawn per link, name and header comment (parameters and optimal length) filled.
/// Throws std::invalid_argument for options out of range.
ProblemSpec generate_spec(const GeneratorOptions& options);

/// The PDDL text of the generated problem (in the variant's encoding when options.variant is set).
std::string generate_problem(const GeneratorOptions& options);

/// A small, fast generator with the same output everywhere (std:: distributions differ between standard
/// libraries): xoshiro256** seeded through splitmix64.
class Random {
 public:
  explicit Random(std::uint64_t seed);
  std::uint64_t next();
  /// Uniform in [0, bound), without modulo bias; bound > 0.
  std::uint64_t below(std::uint64_t bound);
  /// Uniform in [0, 1) with 53 random bits.
  double unit();
  /// Approximately standard normal: the sum of 12 uniforms minus 6 (Irwin–Hall), plain IEEE additions only, so
  /// the value is bit-identical on every platform (no libm call involved).
  double normal();

 private:
  std::uint64_t state_[4];
};

}  // namespace artiplan::articulated
