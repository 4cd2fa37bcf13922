#include <gtest/gtest.h>

#include "artiplan/perception/perceive.hpp"

namespace artiplan::perception {
namespace {

TEST(Discretise, NearestMultipleAndDeviation) {
  const Discretised d = discretise({0.4, 89.0, 181.0, 359.5, -44.0, 720.0 + 46.0}, 45);
  EXPECT_EQ(d.steps, (std::vector<int>{0, 2, 4, 0, 7, 1}));
  EXPECT_NEAR(d.deviation_deg[0], 0.4, 1e-12);
  EXPECT_NEAR(d.deviation_deg[1], -1.0, 1e-12);
  EXPECT_NEAR(d.deviation_deg[3], -0.5, 1e-12);
  EXPECT_NEAR(d.deviation_deg[4], 1.0, 1e-12);
  EXPECT_NEAR(d.deviation_deg[5], 1.0, 1e-12);
}

TEST(Discretise, RejectsGranularityThatDoesNotDivide360) {
  EXPECT_THROW(discretise({1.0}, 7), std::invalid_argument);
  EXPECT_THROW(discretise({1.0}, 0), std::invalid_argument);
}

TEST(Discretise, RelativeAndAbsoluteStepsAreInverse) {
  const std::vector<int> absolute{0, 3, 2, 11, 11, 5};
  const std::vector<int> relative = relative_steps_from_absolute(absolute, 30);
  EXPECT_EQ(relative, (std::vector<int>{0, 3, 11, 9, 0, 6}));
  EXPECT_EQ(absolute_steps_from_relative(relative, 30), absolute);
}

TEST(Discretise, DefaultToleranceIsAQuarterStepCappedAtTen) {
  PerceptionOptions options;
  options.granularity_deg = 90;
  EXPECT_DOUBLE_EQ(options.tolerance_deg(), 10);
  options.granularity_deg = 30;
  EXPECT_DOUBLE_EQ(options.tolerance_deg(), 7.5);
  options.angle_tolerance_deg = 3;
  EXPECT_DOUBLE_EQ(options.tolerance_deg(), 3);
}

}  // namespace
}  // namespace artiplan::perception

#include "artiplan/perception/noise_study.hpp"

namespace artiplan::perception {
namespace {

TEST(NoiseStudy, NoNoiseNoError) {
  const ReadingErrorRates r = reading_error_rates(10, 30, 0.0, 200, 1);
  EXPECT_EQ(r.conditional, 0);
  EXPECT_EQ(r.basic_from_tags, 0);
  EXPECT_EQ(r.basic_forward, 0);
}

TEST(NoiseStudy, RelativeReadingsFailMoreAndWorsenWithLinks) {
  // σ = 5°, δ = 30°: per reading P(|e| > 15°) ≈ 0.27 %; differences of two tags ≈ 3.4 %.
  const ReadingErrorRates few = reading_error_rates(2, 30, 5.0, 4000, 9);
  const ReadingErrorRates many = reading_error_rates(12, 30, 5.0, 4000, 9);
  EXPECT_LT(few.conditional, 0.02);
  EXPECT_GT(many.basic_from_tags, many.conditional * 3);
  EXPECT_GT(many.basic_forward, many.basic_from_tags);
  EXPECT_GT(many.basic_forward, few.basic_forward * 2);
  EXPECT_NEAR(many.basic_from_tags, 1 - std::pow(1 - 0.0339, 12), 0.06);
  EXPECT_EQ(reading_error_rates(12, 30, 5.0, 4000, 9).conditional, many.conditional);  // deterministic
}

}  // namespace
}  // namespace artiplan::perception
