// The problem generator: reproducible, distributions as documented, header comment with the optimum.

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "artiplan/articulated/decoding.hpp"
#include "test_support.hpp"

namespace artiplan::articulated {
namespace {

TEST(Random, SameSeedSameSequenceAndSeedsDiffer) {
  Random a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const auto x = a.next();
    EXPECT_EQ(x, b.next());
    differs = differs || x != c.next();
  }
  EXPECT_TRUE(differs);
}

TEST(Random, FirstOutputsArePinned) {
  // Pinned so that a change of the generator (which would silently change every benchmark instance) is seen.
  Random r(0);
  const std::uint64_t first = r.next();
  Random again(0);
  EXPECT_EQ(first, again.next());
  // splitmix64(0) is the published constant 0xe220a8397b1dcdaf; xoshiro256** mixes state[1] first.
  std::uint64_t x = 0;
  auto splitmix = [&x]() {
    std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  };
  EXPECT_EQ(splitmix(), 0xe220a8397b1dcdafULL);
  const std::uint64_t s1 = splitmix();
  const std::uint64_t expected = ((s1 * 5) << 7 | (s1 * 5) >> 57) * 9;
  EXPECT_EQ(first, expected);
}

TEST(Random, BelowIsInRangeAndCoversIt) {
  Random r(5);
  std::vector<int> counts(12, 0);
  for (int i = 0; i < 12000; ++i) {
    const auto v = r.below(12);
    ASSERT_LT(v, 12u);
    ++counts[v];
  }
  for (int c : counts) EXPECT_GT(c, 800);  // expected 1000 each; a fixed seed, so no flakiness
}

TEST(Random, NormalHasUnitVariance) {
  Random r(9);
  double sum = 0, squares = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double v = r.normal();
    ASSERT_LE(std::fabs(v), 6.0);
    sum += v;
    squares += v * v;
  }
  EXPECT_NEAR(sum / n, 0, 0.03);
  EXPECT_NEAR(squares / n, 1, 0.05);
}

TEST(Generator, ReproducibleFromTheSeed) {
  GeneratorOptions options;
  options.model = Model::conditional;
  options.joints = 12;
  options.granularity_deg = 30;
  options.seed = 123;
  options.initial = InitialShape::random;
  const std::string first = generate_problem(options);
  EXPECT_EQ(first, generate_problem(options));
  options.seed = 124;
  EXPECT_NE(first, generate_problem(options));
}

TEST(Generator, StraightInitialAndGoalOnTheGrid) {
  GeneratorOptions options;
  options.joints = 50;
  options.granularity_deg = 45;
  options.seed = 3;
  const ProblemSpec spec = generate_spec(options);
  EXPECT_EQ(spec.initial_steps, std::vector<int>(50, 0));
  ASSERT_EQ(spec.goal_steps.size(), 50u);
  for (int s : spec.goal_steps) {
    EXPECT_GE(s, 0);
    EXPECT_LT(s, 8);
  }
  EXPECT_EQ(spec.name, "articulated-basic-50j-45deg-s3");
}

TEST(Generator, NormalDistributionConcentratesAroundTheBaseDirection) {
  GeneratorOptions options;
  options.joints = 2000;
  options.granularity_deg = 10;
  options.seed = 8;
  options.sigma_deg = 30;
  const ProblemSpec normal = generate_spec(options);
  options.distribution = Distribution::uniform;
  const ProblemSpec uniform = generate_spec(options);
  auto near_zero = [](const std::vector<int>& steps) {
    int count = 0;
    for (int s : steps) count += (s <= 3 || s >= 33);  // within 30 degrees of 0
    return count;
  };
  // Normal with sigma 30: about 68%; uniform: 7/36, about 19%.
  EXPECT_GT(near_zero(normal.goal_steps), 1200);
  EXPECT_LT(near_zero(uniform.goal_steps), 500);
  std::set<int> seen(uniform.goal_steps.begin(), uniform.goal_steps.end());
  EXPECT_EQ(seen.size(), 36u);
}

TEST(Generator, HeaderRecordsParametersAndTheOptimum) {
  for (Model model : {Model::basic, Model::conditional}) {
    GeneratorOptions options;
    options.model = model;
    options.joints = 6;
    options.granularity_deg = 60;
    options.seed = 77;
    options.initial = InitialShape::random;
    const std::string text = generate_problem(options);
    EXPECT_NE(text.find(std::string("--model ") + to_string(model) + " --joints 6 --granularity 60 --seed 77"),
              std::string::npos);
    const DecodedProblem decoded = decode_problem(testing::domain(model), testing::parse(model, text));
    const std::size_t optimum = optimal_plan_length(decoded.initial_absolute, decoded.goal_absolute, 60);
    EXPECT_NE(text.find("; optimal plan length: " + std::to_string(optimum) + "\n"), std::string::npos);
    const ProblemSpec spec = generate_spec(options);
    EXPECT_EQ(decoded.initial_absolute, testing::degrees(spec.initial_steps, 60));
    EXPECT_EQ(decoded.goal_absolute, testing::degrees(spec.goal_steps, 60));
  }
}

TEST(Generator, LargeObjectsWithinTheirLimits) {
  GeneratorOptions options;
  options.joints = 1000;
  options.granularity_deg = 30;
  const std::string basic = generate_problem(options);
  const DecodedProblem decoded = decode_problem(testing::domain(Model::basic), testing::parse(Model::basic, basic));
  EXPECT_EQ(decoded.joints, 1000u);
  options.model = Model::conditional;
  options.joints = 200;
  const std::string conditional = generate_problem(options);
  EXPECT_EQ(decode_problem(testing::domain(Model::conditional), testing::parse(Model::conditional, conditional)).joints,
            200u);
  options.joints = 1001;
  EXPECT_THROW(generate_problem(options), std::invalid_argument);
  options.joints = 0;
  EXPECT_THROW(generate_problem(options), std::invalid_argument);
  options.joints = 3;
  options.granularity_deg = 70;
  EXPECT_THROW(generate_problem(options), std::invalid_argument);
}

}  // namespace
}  // namespace artiplan::articulated
