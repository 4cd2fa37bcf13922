// Trajectory times from velocity limits.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "artiplan/ros/trajectory.hpp"

namespace artiplan::ros {
namespace {

TEST(RosTrajectory, EachSegmentTakesWhatItsSlowestJointNeeds) {
  const std::vector<std::string> joints{"a", "b"};
  const VelocityLimits limits{{"a", 1.5}, {"b", 4.0}};
  Eigen::VectorXd from(2), p1(2), p2(2);
  from << 0, 0;
  p1 << 0.3, 0.4;   // a needs 0.2 s, b 0.1 s
  p2 << 0.3, -1.6;  // b needs 0.5 s
  const std::vector<TimedWaypoint> timed = time_waypoints(joints, from, {p1, p2}, limits);
  ASSERT_EQ(timed.size(), 2U);
  EXPECT_NEAR(timed[0].time_from_start_s, 0.2, 1e-12);
  EXPECT_NEAR(timed[1].time_from_start_s, 0.7, 1e-12);
  // A waypoint where the arm already is still takes the minimum segment time (times must grow).
  EXPECT_NEAR(time_waypoints(joints, from, {from}, limits, 0.05)[0].time_from_start_s, 0.05, 1e-12);
}

TEST(RosTrajectory, RefusesJointsWithoutALimitAndWaypointsOfTheWrongSize) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(2);
  EXPECT_THROW(time_waypoints({"a", "c"}, q, {q}, {{"a", 1.0}}), std::invalid_argument);
  EXPECT_THROW(time_waypoints({"a"}, q, {q}, {{"a", 1.0}}), std::invalid_argument);
}

TEST(RosTrajectory, ReadsBaxtersVelocityLimitsFromItsUrdf) {
  std::ifstream in(std::string(ARTIPLAN_SOURCE_DIR) + "/robots/baxter.urdf");
  std::stringstream text;
  text << in.rdbuf();
  const VelocityLimits limits = velocity_limits_from_urdf(text.str(), "baxter.urdf");
  EXPECT_DOUBLE_EQ(limits.at("left_s0"), 1.5);
  EXPECT_DOUBLE_EQ(limits.at("left_e1"), 1.5);
  EXPECT_DOUBLE_EQ(limits.at("right_w2"), 4.0);
  EXPECT_THROW(velocity_limits_from_urdf("<robot", "broken"), std::invalid_argument);
}

}  // namespace
}  // namespace artiplan::ros
