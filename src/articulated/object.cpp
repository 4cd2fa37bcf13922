#include "artiplan/articulated/object.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace artiplan::articulated {

double normalize_degrees(double degrees) {
  if (!std::isfinite(degrees)) throw std::invalid_argument("angle is not a finite number");
  double result = std::fmod(degrees, 360.0);
  if (result < 0) result += 360.0;
  // -1e-15 + 360 rounds to 360.0, and fmod can return -0.0: both must come out as 0.
  if (result >= 360.0 || result == 0.0) result = 0.0;
  return result;
}

std::vector<double> to_relative(const std::vector<double>& absolute) {
  std::vector<double> relative(absolute.size());
  double upstream = 0;  // the hidden link l0 defines orientation 0
  for (std::size_t i = 0; i < absolute.size(); ++i) {
    relative[i] = normalize_degrees(absolute[i] - upstream);
    upstream = absolute[i];
  }
  return relative;
}

std::vector<double> to_absolute(const std::vector<double>& relative) {
  std::vector<double> absolute(relative.size());
  double orientation = 0;
  for (std::size_t i = 0; i < relative.size(); ++i) {
    // Normalising at each step keeps the running sum small, so long chains accumulate no drift.
    orientation = normalize_degrees(orientation + relative[i]);
    absolute[i] = orientation;
  }
  return absolute;
}

std::vector<Point2> chain_points(const ArticulatedObject& object, const std::vector<double>& absolute) {
  if (absolute.size() != object.num_links())
    throw std::invalid_argument("configuration has " + std::to_string(absolute.size()) + " orientations, object has " +
                                std::to_string(object.num_links()) + " links");
  constexpr double radians_per_degree = 3.14159265358979323846 / 180.0;
  std::vector<Point2> points;
  points.reserve(absolute.size() + 1);
  Point2 joint{object.base.x, object.base.y};
  points.push_back(joint);
  for (std::size_t i = 0; i < absolute.size(); ++i) {
    const double heading = normalize_degrees(object.base.theta_deg + absolute[i]) * radians_per_degree;
    joint.x += object.link_lengths[i] * std::cos(heading);
    joint.y += object.link_lengths[i] * std::sin(heading);
    points.push_back(joint);
  }
  return points;
}

std::vector<double> apply_rotation(const std::vector<double>& absolute, const Rotation& rotation) {
  if (rotation.joint < 1 || rotation.joint > absolute.size())
    throw std::invalid_argument("rotation about joint j" + std::to_string(rotation.joint) + " of an object with " +
                                std::to_string(absolute.size()) + " joints");
  if (rotation.direction != 1 && rotation.direction != -1)
    throw std::invalid_argument("rotation direction must be +1 or -1, got " + std::to_string(rotation.direction));
  std::vector<double> after = absolute;
  const double turn = rotation.direction * rotation.angle_deg;
  for (std::size_t i = rotation.joint - 1; i < after.size(); ++i) after[i] = normalize_degrees(after[i] + turn);
  return after;
}

}  // namespace artiplan::articulated
