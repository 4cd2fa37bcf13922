// The kinematic model: angle conversions, planar forward kinematics, rotations.

#include <gtest/gtest.h>

#include <cmath>

#include "artiplan/articulated/generator.hpp"
#include "artiplan/articulated/object.hpp"

namespace artiplan::articulated {
namespace {

TEST(NormalizeDegrees, WrapsIntoHalfOpenCircle) {
  EXPECT_DOUBLE_EQ(normalize_degrees(0), 0);
  EXPECT_DOUBLE_EQ(normalize_degrees(360), 0);
  EXPECT_DOUBLE_EQ(normalize_degrees(-90), 270);
  EXPECT_DOUBLE_EQ(normalize_degrees(725), 5);
  EXPECT_DOUBLE_EQ(normalize_degrees(-720), 0);
  EXPECT_FALSE(std::signbit(normalize_degrees(-0.0)));
  // A tiny negative value must not come out as 360 after rounding.
  const double tiny = normalize_degrees(-1e-15);
  EXPECT_GE(tiny, 0);
  EXPECT_LT(tiny, 360);
  EXPECT_THROW(normalize_degrees(std::nan("")), std::invalid_argument);
}

TEST(Conversions, RelativeAnglesAreDifferencesFromTheUpstreamLink) {
  // l0 is the frame: j1's angle is l1's own orientation.
  const std::vector<double> absolute{90, 90, 0, 300};
  EXPECT_EQ(to_relative(absolute), (std::vector<double>{90, 0, 270, 300}));
  EXPECT_EQ(to_absolute({90, 0, 270, 300}), absolute);
  EXPECT_TRUE(to_relative({}).empty());
}

TEST(Conversions, RoundTripOnRandomConfigurations) {
  Random random(7);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> absolute(1 + random.below(30));
    for (double& a : absolute) a = static_cast<double>(random.below(12)) * 30;
    EXPECT_EQ(to_absolute(to_relative(absolute)), absolute);
    std::vector<double> relative(absolute.size());
    for (double& r : relative) r = static_cast<double>(random.below(72)) * 5;
    EXPECT_EQ(to_relative(to_absolute(relative)), relative);
  }
}

TEST(ForwardKinematics, ChainOfLinksFromTheBasePose) {
  ArticulatedObject object{{0.4, 0.2, 0.1}, Pose2{1.0, 2.0, 90}};
  // Straight chain along the base heading (the table's +y here).
  auto points = chain_points(object, {0, 0, 0});
  ASSERT_EQ(points.size(), 4u);
  EXPECT_NEAR(points[0].x, 1.0, 1e-12);
  EXPECT_NEAR(points[0].y, 2.0, 1e-12);
  EXPECT_NEAR(points[3].x, 1.0, 1e-12);
  EXPECT_NEAR(points[3].y, 2.7, 1e-12);
  // l2 turned a quarter left of l0's heading: it points along the table's -x.
  points = chain_points(object, {0, 90, 180});
  EXPECT_NEAR(points[1].y, 2.4, 1e-12);
  EXPECT_NEAR(points[2].x, 0.8, 1e-12);
  EXPECT_NEAR(points[2].y, 2.4, 1e-12);
  EXPECT_NEAR(points[3].x, 0.8, 1e-12);
  EXPECT_NEAR(points[3].y, 2.3, 1e-12);
  EXPECT_THROW(chain_points(object, {0, 0}), std::invalid_argument);
}

TEST(ForwardKinematics, LinkLengthsArePreserved) {
  ArticulatedObject object{{0.3, 0.25, 0.2, 0.15}, Pose2{0.1, -0.2, 33}};
  const auto points = chain_points(object, {17, 250, 301.5, 90});
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_NEAR(std::hypot(points[i + 1].x - points[i].x, points[i + 1].y - points[i].y), object.link_lengths[i],
                1e-12);
}

TEST(Rotation, TurnsTheDownstreamPartOnly) {
  const std::vector<double> absolute{0, 90, 90, 180};
  EXPECT_EQ(apply_rotation(absolute, {3, +1, 90}), (std::vector<double>{0, 90, 180, 270}));
  EXPECT_EQ(apply_rotation(absolute, {1, -1, 90}), (std::vector<double>{270, 0, 0, 90}));
  EXPECT_EQ(apply_rotation(absolute, {4, -1, 30}), (std::vector<double>{0, 90, 90, 150}));
  EXPECT_THROW(apply_rotation(absolute, {0, 1, 90}), std::invalid_argument);
  EXPECT_THROW(apply_rotation(absolute, {5, 1, 90}), std::invalid_argument);
  EXPECT_THROW(apply_rotation(absolute, {2, 0, 90}), std::invalid_argument);
}

TEST(Rotation, ChangesOnlyThePivotsRelativeAngle) {
  Random random(11);
  for (int trial = 0; trial < 100; ++trial) {
    std::vector<double> absolute(2 + random.below(10));
    for (double& a : absolute) a = static_cast<double>(random.below(8)) * 45;
    const Rotation r{1 + random.below(absolute.size()), random.below(2) ? 1 : -1, 45};
    const auto before = to_relative(absolute);
    const auto after = to_relative(apply_rotation(absolute, r));
    for (std::size_t i = 0; i < before.size(); ++i) {
      const double expected = i + 1 == r.joint ? normalize_degrees(before[i] + r.direction * 45) : before[i];
      EXPECT_DOUBLE_EQ(after[i], expected) << "joint " << i + 1;
    }
  }
}

TEST(Rotation, MovesNoJointUpstreamOfThePivot) {
  ArticulatedObject object{{0.2, 0.2, 0.2, 0.2, 0.2}, Pose2{}};
  const std::vector<double> absolute{0, 60, 120, 60, 300};
  const auto before = chain_points(object, absolute);
  const auto after = chain_points(object, apply_rotation(absolute, {3, +1, 60}));
  for (std::size_t i = 0; i < 3; ++i) {  // j1, j2, j3: the pivot j3 stays where it is
    EXPECT_NEAR(after[i].x, before[i].x, 1e-12);
    EXPECT_NEAR(after[i].y, before[i].y, 1e-12);
  }
  // Downstream points keep their distance from the pivot.
  for (std::size_t i = 3; i < after.size(); ++i)
    EXPECT_NEAR(std::hypot(after[i].x - after[2].x, after[i].y - after[2].y),
                std::hypot(before[i].x - before[2].x, before[i].y - before[2].y), 1e-12);
}

}  // namespace
}  // namespace artiplan::articulated
