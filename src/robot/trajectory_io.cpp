// trajectory.json, trajectory.csv and the SVG plot of joint positions over time.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "artiplan/robot/trajectory.hpp"

namespace artiplan::robot {

namespace {

using nlohmann::json;

json vector_json(const Eigen::VectorXd& v) {
  json out = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(v[i]);
  return out;
}

std::string number(double value, const char* format = "%.6g") {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

}  // namespace

std::string write_trajectory_json(const Trajectory& trajectory, const std::string& robot_name) {
  json document;
  document["format"] = "artiplan-trajectory";
  document["version"] = 1;
  document["robot"] = robot_name;
  document["units"] = {{"time", "s"}, {"positions", "rad"}, {"velocities", "rad/s"}};
  document["interpolation"] = "cubic_hermite";
  document["duration"] = trajectory.duration();
  document["max_acceleration"] = trajectory.max_acceleration;
  document["arms"] = json::array();
  for (std::size_t a = 0; a < trajectory.arm_names.size(); ++a) {
    json points = json::array();
    for (const TrajectoryPoint& point : trajectory.points)
      points.push_back({{"t", point.time},
                        {"positions", vector_json(point.positions[a])},
                        {"velocities", vector_json(point.velocities[a])}});
    json gripper = json::array();
    for (const GripperEvent& event : trajectory.grippers)
      if (event.arm == a) gripper.push_back({{"t", event.time}, {"state", event.closed ? "closed" : "open"}});
    document["arms"].push_back({{"name", trajectory.arm_names[a]},
                                {"joints", trajectory.joint_names[a]},
                                {"lower", vector_json(trajectory.lower[a])},
                                {"upper", vector_json(trajectory.upper[a])},
                                {"max_velocity", vector_json(trajectory.max_velocity[a])},
                                {"points", points},
                                {"gripper", gripper}});
  }
  document["segments"] = json::array();
  for (const TrajectorySegment& segment : trajectory.segments)
    document["segments"].push_back({{"step", segment.step},
                                    {"kind", segment.kind},
                                    {"arm", segment.arm},
                                    {"planner", segment.planner},
                                    {"start", segment.start},
                                    {"end", segment.end}});
  return document.dump(1) + "\n";
}

std::string write_trajectory_csv(const Trajectory& trajectory) {
  std::ostringstream csv;
  csv << "time";
  for (const auto& names : trajectory.joint_names)
    for (const std::string& name : names) csv << ',' << name;
  for (const auto& names : trajectory.joint_names)
    for (const std::string& name : names) csv << ',' << name << "_velocity";
  csv << '\n';
  for (const TrajectoryPoint& point : trajectory.points) {
    csv << number(point.time, "%.6f");
    for (const Eigen::VectorXd& q : point.positions)
      for (Eigen::Index j = 0; j < q.size(); ++j) csv << ',' << number(q[j], "%.6f");
    for (const Eigen::VectorXd& v : point.velocities)
      for (Eigen::Index j = 0; j < v.size(); ++j) csv << ',' << number(v[j], "%.6f");
    csv << '\n';
  }
  return csv.str();
}

std::string write_trajectory_svg(const Trajectory& trajectory, const std::string& caption) {
  constexpr double width = 1100, panel_height = 300, left = 60, right = 150, top = 40, gap = 40;
  static const char* colours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                  "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
  const std::size_t arms = trajectory.arm_names.size();
  const double height = top + static_cast<double>(arms) * (panel_height + gap) + 10;
  const double duration = std::max(trajectory.duration(), 1e-6);
  const double plot_width = width - left - right;
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << left << "\" y=\"22\" font-size=\"15\">";
  for (char c : caption) svg << (c == '<' ? std::string("&lt;") : c == '&' ? std::string("&amp;") : std::string(1, c));
  svg << "</text>\n";
  for (std::size_t a = 0; a < arms; ++a) {
    const double y0 = top + static_cast<double>(a) * (panel_height + gap);
    // The vertical range covers every joint's limits (finite ones) and the motion itself.
    double low = -1, high = 1;
    for (Eigen::Index j = 0; j < trajectory.lower[a].size(); ++j) {
      if (std::isfinite(trajectory.lower[a][j])) low = std::min(low, trajectory.lower[a][j]);
      if (std::isfinite(trajectory.upper[a][j])) high = std::max(high, trajectory.upper[a][j]);
    }
    for (const TrajectoryPoint& point : trajectory.points) {
      low = std::min(low, point.positions[a].minCoeff());
      high = std::max(high, point.positions[a].maxCoeff());
    }
    const auto x_of = [&](double t) { return left + t / duration * plot_width; };
    const auto y_of = [&](double q) { return y0 + panel_height - (q - low) / (high - low) * panel_height; };
    svg << "<rect x=\"" << left << "\" y=\"" << y0 << "\" width=\"" << plot_width << "\" height=\"" << panel_height
        << "\" fill=\"#fafafa\" stroke=\"#999\"/>\n";
    for (const TrajectorySegment& segment : trajectory.segments)
      if (segment.arm == trajectory.arm_names[a] && segment.kind == "arc")
        svg << "<rect x=\"" << number(x_of(segment.start)) << "\" y=\"" << y0 << "\" width=\""
            << number(std::max(0.5, x_of(segment.end) - x_of(segment.start))) << "\" height=\"" << panel_height
            << "\" fill=\"#fde9c8\"/>\n";
      else if (segment.arm == trajectory.arm_names[a] && segment.planner == "rrt-connect")
        svg << "<rect x=\"" << number(x_of(segment.start)) << "\" y=\"" << y0 << "\" width=\""
            << number(std::max(0.5, x_of(segment.end) - x_of(segment.start))) << "\" height=\"" << panel_height
            << "\" fill=\"#dcecf9\"/>\n";
    svg << "<text x=\"" << left << "\" y=\"" << y0 - 6 << "\" font-size=\"13\">" << trajectory.arm_names[a]
        << " arm: joint positions (rad) over time (s); dashed: limits; orange: turning a link; blue: planned transit"
        << "</text>\n";
    for (double q = std::ceil(low); q <= high; q += 1)
      svg << "<text x=\"" << left - 8 << "\" y=\"" << number(y_of(q) + 4) << "\" text-anchor=\"end\">" << number(q)
          << "</text>\n";
    const double tick = std::pow(10.0, std::floor(std::log10(duration / 2)));
    for (double t = 0; t <= duration + 1e-9; t += tick * (duration / tick > 10 ? 5 : 1))
      svg << "<text x=\"" << number(x_of(t)) << "\" y=\"" << y0 + panel_height + 14 << "\" text-anchor=\"middle\">"
          << number(t) << "</text>\n";
    for (Eigen::Index j = 0; j < trajectory.lower[a].size(); ++j) {
      const char* colour = colours[static_cast<std::size_t>(j) % 10];
      for (const double limit : {trajectory.lower[a][j], trajectory.upper[a][j]})
        if (std::isfinite(limit))
          svg << "<line x1=\"" << left << "\" x2=\"" << left + plot_width << "\" y1=\"" << number(y_of(limit))
              << "\" y2=\"" << number(y_of(limit)) << "\" stroke=\"" << colour
              << "\" stroke-dasharray=\"6,4\" opacity=\"0.6\"/>\n";
      // Sampled between knots with the same Hermite interpolation a controller would use.
      svg << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"1.5\" points=\"";
      for (std::size_t k = 0; k + 1 < trajectory.points.size(); ++k) {
        const TrajectoryPoint& p0 = trajectory.points[k];
        const TrajectoryPoint& p1 = trajectory.points[k + 1];
        const double h = p1.time - p0.time;
        const int samples = h > 0 ? 4 : 1;
        for (int i = 0; i < samples; ++i) {
          const double s = static_cast<double>(i) / samples;
          const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s;
          const double h01 = -2 * s * s * s + 3 * s * s, h11 = s * s * s - s * s;
          const double q = h00 * p0.positions[a][j] + h10 * h * p0.velocities[a][j] + h01 * p1.positions[a][j] +
                           h11 * h * p1.velocities[a][j];
          svg << number(x_of(p0.time + s * h), "%.1f") << ',' << number(y_of(q), "%.1f") << ' ';
        }
      }
      if (!trajectory.points.empty())
        svg << number(x_of(trajectory.points.back().time), "%.1f") << ','
            << number(y_of(trajectory.points.back().positions[a][j]), "%.1f");
      svg << "\"/>\n";
      svg << "<text x=\"" << left + plot_width + 8 << "\" y=\"" << y0 + 16 + 16 * static_cast<double>(j) << "\" fill=\""
          << colour << "\">" << trajectory.joint_names[a][static_cast<std::size_t>(j)] << "</text>\n";
    }
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace artiplan::robot
