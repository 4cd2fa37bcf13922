#include "artiplan/pipeline/collision.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

namespace artiplan::pipeline {

namespace {

using articulated::Point2;

double distance_point_segment(const Point2& p, const Point2& a, const Point2& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double length2 = dx * dx + dy * dy;
  double t = length2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / length2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

double cross(const Point2& o, const Point2& a, const Point2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

double distance_segments(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const double d1 = cross(a, b, c), d2 = cross(a, b, d), d3 = cross(c, d, a), d4 = cross(c, d, b);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return 0;
  return std::min({distance_point_segment(a, c, d), distance_point_segment(b, c, d), distance_point_segment(c, a, b),
                   distance_point_segment(d, a, b)});
}

}  // namespace

bool self_colliding(const articulated::ArticulatedObject& object, const std::vector<double>& absolute_deg,
                    double clearance_m) {
  const std::vector<Point2> p = articulated::chain_points(object, absolute_deg);
  const std::size_t n = absolute_deg.size();
  for (std::size_t i = 0; i < n; ++i) {
    // Neighbours share a joint: they collide only when folded back onto each other.
    if (i + 1 < n) {
      const double fold = std::fabs(articulated::normalize_degrees(absolute_deg[i + 1] - absolute_deg[i]) - 180);
      if (fold < 1e-6) return true;
    }
    for (std::size_t k = i + 2; k < n; ++k)
      if (distance_segments(p[i], p[i + 1], p[k], p[k + 1]) < 2 * clearance_m) return true;
  }
  return false;
}

search::StatePruner configuration_pruner(const articulated::Codec::Binding& binding,
                                         std::function<bool(const std::vector<double>& absolute_deg)> accept) {
  return [&binding, accept = std::move(accept)](const search::StateView& state) {
    return accept(binding.absolute_deg(state));
  };
}

}  // namespace artiplan::pipeline
