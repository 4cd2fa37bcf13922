#include "artiplan/pipeline/storyboard.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <sstream>

namespace artiplan::pipeline {

namespace {

constexpr double panel_size = 220;  // px
constexpr double panel_margin = 14;
constexpr double title_height = 22;

std::string format_number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f", value);
  return buffer;
}

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

struct Bounds {
  double min_x = std::numeric_limits<double>::max(), min_y = min_x;
  double max_x = std::numeric_limits<double>::lowest(), max_y = max_x;
  void add(const articulated::Point2& p) {
    min_x = std::min(min_x, p.x), max_x = std::max(max_x, p.x);
    min_y = std::min(min_y, p.y), max_y = std::max(max_y, p.y);
  }
};

// Maps table coordinates (metres, y up) into a panel (pixels, y down), the same scale for every panel.
struct View {
  double scale = 1, centre_x = 0, centre_y = 0, origin_x = 0, origin_y = 0;
  [[nodiscard]] std::pair<double, double> map(const articulated::Point2& p) const {
    return {origin_x + panel_size / 2 + (p.x - centre_x) * scale,
            origin_y + title_height + (panel_size - title_height) / 2 - (p.y - centre_y) * scale};
  }
};

void polyline(std::ostringstream& svg, const View& view, const std::vector<articulated::Point2>& points,
              const char* style) {
  svg << "<polyline fill=\"none\" " << style << " points=\"";
  for (const articulated::Point2& p : points) {
    const auto [x, y] = view.map(p);
    svg << format_number(x) << ',' << format_number(y) << ' ';
  }
  svg << "\"/>\n";
}

void dot(std::ostringstream& svg, const View& view, const articulated::Point2& p, double radius, const char* style) {
  const auto [x, y] = view.map(p);
  svg << "<circle cx=\"" << format_number(x) << "\" cy=\"" << format_number(y) << "\" r=\"" << radius << "\" " << style
      << "/>\n";
}

articulated::Point2 midpoint(const articulated::Point2& a, const articulated::Point2& b) {
  return {(a.x + b.x) / 2, (a.y + b.y) / 2};
}

/// Convex hull (Andrew's monotone chain), counter-clockwise.
std::vector<articulated::Point2> hull(std::vector<articulated::Point2> points) {
  std::sort(points.begin(), points.end(), [](const articulated::Point2& a, const articulated::Point2& b) {
    return a.x < b.x || (a.x == b.x && a.y < b.y);
  });
  if (points.size() < 3) return points;
  const auto turn = [](const articulated::Point2& o, const articulated::Point2& a, const articulated::Point2& b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
  };
  std::vector<articulated::Point2> out(2 * points.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    while (k >= 2 && turn(out[k - 2], out[k - 1], points[i]) <= 0) --k;
    out[k++] = points[i];
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i > 0; --i) {
    while (k >= lower && turn(out[k - 2], out[k - 1], points[i - 1]) <= 0) --k;
    out[k++] = points[i - 1];
  }
  out.resize(k - 1);
  return out;
}

/// A shape's outline from above: the hull of points on its surface, in the table frame.
std::vector<articulated::Point2> outline(const robot::PlacedShape& placed, const robot::Scene& scene) {
  std::vector<Eigen::Vector3d> local;
  const Eigen::Vector3d& size = placed.shape->size;
  switch (placed.shape->kind) {
    case robot::CollisionShape::Kind::box:
      for (int i = 0; i < 8; ++i)
        local.emplace_back((i & 1 ? 0.5 : -0.5) * size.x(), (i & 2 ? 0.5 : -0.5) * size.y(),
                           (i & 4 ? 0.5 : -0.5) * size.z());
      break;
    case robot::CollisionShape::Kind::cylinder:
      for (int i = 0; i < 16; ++i) {
        const double a = 2 * std::numbers::pi * i / 16;
        for (const double z : {-size.y() / 2, size.y() / 2})
          local.emplace_back(size.x() * std::cos(a), size.x() * std::sin(a), z);
      }
      break;
    case robot::CollisionShape::Kind::sphere:
      for (int i = 0; i < 16; ++i) {
        const double a = 2 * std::numbers::pi * i / 16;
        local.emplace_back(size.x() * std::cos(a), size.x() * std::sin(a), 0);
      }
      break;
  }
  const double yaw = scene.table.yaw_deg * std::numbers::pi / 180;
  std::vector<articulated::Point2> points;
  for (const Eigen::Vector3d& p : local) {
    const Eigen::Vector3d world = placed.pose * p;
    const double dx = world.x() - scene.table.x, dy = world.y() - scene.table.y;
    points.push_back({std::cos(yaw) * dx + std::sin(yaw) * dy, -std::sin(yaw) * dx + std::cos(yaw) * dy});
  }
  return hull(points);
}

}  // namespace

void add_arm_footprints(std::vector<StoryboardPanel>& panels, const robot::TargetsResult& targets,
                        const robot::CollisionChecker& checker, const robot::Scene& scene) {
  for (std::size_t k = 0; k < targets.steps.size() && k < panels.size(); ++k) {
    const robot::StepTargets& step = targets.steps[k];
    for (std::size_t arm = 0; arm < checker.num_arms(); ++arm) {
      const bool holds = checker.arm(arm).name == step.holding.arm;
      ArmFootprint footprint{checker.arm(arm).name, holds, {}};
      const Eigen::VectorXd& q = holds ? step.holding.q : step.rotating.waypoints.at(1).q;  // [1]: the grasp
      for (const robot::PlacedShape& placed : checker.place_arm(arm, q, true))
        footprint.outlines.push_back(outline(placed, scene));
      panels[k].arms.push_back(std::move(footprint));
    }
  }
}

std::vector<StoryboardPanel> plan_panels(const std::vector<double>& initial_absolute,
                                         const std::vector<articulated::DecodedStep>& steps) {
  std::vector<StoryboardPanel> panels;
  std::vector<double> current = initial_absolute;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const articulated::Rotation& r = steps[i].rotation;
    StoryboardPanel panel;
    panel.title = "step " + std::to_string(i + 1) + ": j" + std::to_string(r.joint) + (r.direction > 0 ? " +" : " -") +
                  format_number(r.angle_deg) + "°";
    panel.absolute_deg = current;
    panel.joint = r.joint;
    panel.direction = r.direction;
    panels.push_back(std::move(panel));
    current = steps[i].absolute_after;
  }
  StoryboardPanel last;
  last.title = steps.empty() ? "no step needed" : "after step " + std::to_string(steps.size());
  last.absolute_deg = current;
  panels.push_back(std::move(last));
  return panels;
}

std::string storyboard_svg(const articulated::ArticulatedObject& object, const std::vector<StoryboardPanel>& panels,
                           const std::vector<double>& goal_absolute, const std::string& caption) {
  // One scale for all panels, from the extent of every configuration drawn.
  Bounds bounds;
  bounds.add({object.base.x, object.base.y});
  for (const StoryboardPanel& panel : panels)
    for (const articulated::Point2& p : articulated::chain_points(object, panel.absolute_deg)) bounds.add(p);
  if (!goal_absolute.empty())
    for (const articulated::Point2& p : articulated::chain_points(object, goal_absolute)) bounds.add(p);
  const double extent = std::max({bounds.max_x - bounds.min_x, bounds.max_y - bounds.min_y, 1e-6});
  const std::size_t columns = std::min<std::size_t>(std::max<std::size_t>(panels.size(), 1), 5);
  const std::size_t rows = (panels.size() + columns - 1) / columns;
  const double width = columns * (panel_size + panel_margin) + panel_margin;
  const double height = rows * (panel_size + panel_margin) + panel_margin + 30 + 16;  // title above, legend below

  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" font-family=\"sans-serif\" font-size=\"13\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << panel_margin << "\" y=\"20\" font-size=\"15\">" << escape(caption) << "</text>\n";
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const StoryboardPanel& panel = panels[i];
    View view;
    view.scale = (panel_size - title_height - 24) / extent;
    view.centre_x = (bounds.min_x + bounds.max_x) / 2;
    view.centre_y = (bounds.min_y + bounds.max_y) / 2;
    view.origin_x = panel_margin + static_cast<double>(i % columns) * (panel_size + panel_margin);
    view.origin_y = 30 + panel_margin + static_cast<double>(i / columns) * (panel_size + panel_margin);
    svg << "<rect x=\"" << view.origin_x << "\" y=\"" << view.origin_y << "\" width=\"" << panel_size << "\" height=\""
        << panel_size << "\" fill=\"" << (panel.replanned ? "#fff4e5" : "#f7f7f7") << "\" stroke=\"#999\"/>\n"
        << "<text x=\"" << view.origin_x + 6 << "\" y=\"" << view.origin_y + 16 << "\">" << escape(panel.title)
        << (panel.replanned ? " (replanned)" : "") << "</text>\n";
    if (!goal_absolute.empty())
      polyline(svg, view, articulated::chain_points(object, goal_absolute),
               "stroke=\"#6c6\" stroke-width=\"3\" stroke-dasharray=\"5,4\" opacity=\"0.7\"");
    // The arms from above, clipped to the panel, under the object.
    if (!panel.arms.empty()) {
      svg << "<clipPath id=\"panel" << i << "\"><rect x=\"" << view.origin_x << "\" y=\""
          << view.origin_y + title_height << "\" width=\"" << panel_size << "\" height=\"" << panel_size - title_height
          << "\"/></clipPath>\n<g clip-path=\"url(#panel" << i << ")\">\n";
      for (const ArmFootprint& arm : panel.arms)
        for (const std::vector<articulated::Point2>& shape : arm.outlines) {
          svg << "<polygon fill=\"" << (arm.holds ? "#27c" : "#d22") << "\" fill-opacity=\"0.12\" stroke=\""
              << (arm.holds ? "#27c" : "#d22") << "\" stroke-opacity=\"0.5\" stroke-width=\"0.8\" points=\"";
          for (const articulated::Point2& p : shape) {
            const auto [x, y] = view.map(p);
            svg << format_number(x) << ',' << format_number(y) << ' ';
          }
          svg << "\"/>\n";
        }
      svg << "</g>\n";
    }
    const std::vector<articulated::Point2> points = articulated::chain_points(object, panel.absolute_deg);
    // The hidden link l0: a short stub behind j1 along the base heading.
    const double hidden_link = extent * 0.12;
    const double heading = object.base.theta_deg * std::numbers::pi / 180;
    polyline(
        svg, view,
        {{object.base.x - hidden_link * std::cos(heading), object.base.y - hidden_link * std::sin(heading)}, points[0]},
        "stroke=\"#bbb\" stroke-width=\"5\"");
    polyline(svg, view, points, "stroke=\"#345\" stroke-width=\"5\" stroke-linecap=\"round\"");
    for (std::size_t j = 0; j + 1 < points.size(); ++j) dot(svg, view, points[j], 3.5, "fill=\"#fff\" stroke=\"#345\"");
    if (panel.joint >= 1 && panel.joint < points.size()) {
      const std::size_t k = panel.joint;  // joint j_k sits at points[k-1]; l_k runs points[k-1]→points[k]
      dot(svg, view, points[k - 1], 8, "fill=\"none\" stroke=\"#d22\" stroke-width=\"2.5\"");
      // Turning hand on l_k (the moving side), holding hand on l_{k-1} (the still side; for j1 the table).
      dot(svg, view, midpoint(points[k - 1], points[k]), 5, "fill=\"#d22\"");
      if (k >= 2) dot(svg, view, midpoint(points[k - 2], points[k - 1]), 5, "fill=\"#27c\"");
      const auto [jx, jy] = view.map(points[k - 1]);
      svg << "<text x=\"" << format_number(jx + 10) << "\" y=\"" << format_number(jy - 10) << "\" fill=\"#d22\">"
          << (panel.direction > 0 ? "&#x21BA;" : "&#x21BB;") << "</text>\n";
    }
  }
  svg << "<text x=\"" << panel_margin << "\" y=\"" << height - 6
      << "\" font-size=\"11\" fill=\"#555\">red ring: joint turned · red dot: turning hand · blue dot: holding hand · "
         "dashed green: goal · shaded: the arms from above at the grasp (blue holds, red turns)</text>\n";
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace artiplan::pipeline
