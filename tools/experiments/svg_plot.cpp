#include "svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace artiplan::experiments {

namespace {

constexpr double width = 720, height = 440;
constexpr double left = 80, right = 190, top = 40, bottom = 60;  // margins; the legend sits on the right
const char* const palette[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                               "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else
      out += c;
  }
  return out;
}

std::string number(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

// An axis mapping data values to pixels, with "nice" tick values.
struct Axis {
  double low = 0, high = 1;
  bool log = false;
  double pixel_low = 0, pixel_high = 1;

  [[nodiscard]] double transform(double v) const { return log ? std::log10(v) : v; }
  [[nodiscard]] double pixel(double v) const {
    const double t = (transform(v) - transform(low)) / (transform(high) - transform(low));
    return pixel_low + t * (pixel_high - pixel_low);
  }
  [[nodiscard]] std::vector<double> ticks() const {
    std::vector<double> out;
    if (log) {
      for (double p = std::floor(std::log10(low)); p <= std::ceil(std::log10(high)); ++p) {
        const double v = std::pow(10.0, p);
        if (v >= low * 0.999 && v <= high * 1.001) out.push_back(v);
      }
      return out;
    }
    const double span = high - low;
    const double raw = span / 6;
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    double step = magnitude;
    for (double m : {1.0, 2.0, 5.0, 10.0})
      if (m * magnitude >= raw) {
        step = m * magnitude;
        break;
      }
    for (double v = std::ceil(low / step) * step; v <= high + step * 1e-9; v += step) out.push_back(v);
    return out;
  }
};

Axis make_axis(double low, double high, bool log, double pixel_low, double pixel_high) {
  Axis axis{low, high, log, pixel_low, pixel_high};
  if (log) {
    axis.low = std::pow(10.0, std::floor(std::log10(low)));
    axis.high = std::pow(10.0, std::ceil(std::log10(high)));
    if (axis.high <= axis.low) axis.high = axis.low * 10;
  } else {
    if (axis.high <= axis.low) axis.high = axis.low + 1;
    const double pad = (axis.high - axis.low) * 0.05;
    axis.low = axis.low >= 0 && axis.low - pad < 0 ? 0 : axis.low - pad;
    axis.high += pad;
  }
  return axis;
}

}  // namespace

std::string line_plot_svg(const PlotSpec& spec, const std::vector<PlotLine>& lines) {
  double x_low = std::numeric_limits<double>::infinity(), x_high = -x_low, y_low = x_low, y_high = -x_low;
  for (const PlotLine& line : lines)
    for (auto [x, y] : line.points) {
      if ((spec.log_x && x <= 0) || (spec.log_y && y <= 0)) continue;
      x_low = std::min(x_low, x);
      x_high = std::max(x_high, x);
      y_low = std::min(y_low, y);
      y_high = std::max(y_high, y);
    }
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << (left + (width - left - right) / 2) << "\" y=\"22\" text-anchor=\"middle\" font-size=\"14\">"
      << escape(spec.title) << "</text>\n";
  if (!std::isfinite(x_low)) {
    svg << "<text x=\"" << width / 2 << "\" y=\"" << height / 2 << "\" text-anchor=\"middle\">no data</text>\n</svg>\n";
    return svg.str();
  }
  const Axis x = make_axis(x_low, x_high, spec.log_x, left, width - right);
  const Axis y = make_axis(y_low, y_high, spec.log_y, height - bottom, top);

  // Frame, grid and ticks.
  svg << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << (width - left - right) << "\" height=\""
      << (height - top - bottom) << "\" fill=\"none\" stroke=\"black\"/>\n";
  for (double t : x.ticks()) {
    const double px = x.pixel(t);
    svg << "<line x1=\"" << px << "\" y1=\"" << top << "\" x2=\"" << px << "\" y2=\"" << (height - bottom)
        << "\" stroke=\"#ddd\"/>\n<text x=\"" << px << "\" y=\"" << (height - bottom + 16)
        << "\" text-anchor=\"middle\">" << number(t) << "</text>\n";
  }
  for (double t : y.ticks()) {
    const double py = y.pixel(t);
    svg << "<line x1=\"" << left << "\" y1=\"" << py << "\" x2=\"" << (width - right) << "\" y2=\"" << py
        << "\" stroke=\"#ddd\"/>\n<text x=\"" << (left - 6) << "\" y=\"" << (py + 4) << "\" text-anchor=\"end\">"
        << number(t) << "</text>\n";
  }
  svg << "<text x=\"" << (left + (width - left - right) / 2) << "\" y=\"" << (height - 18)
      << "\" text-anchor=\"middle\">" << escape(spec.x_label) << "</text>\n"
      << "<text transform=\"translate(20," << (top + (height - top - bottom) / 2)
      << ") rotate(-90)\" text-anchor=\"middle\">" << escape(spec.y_label) << "</text>\n";

  // Lines with markers, and the legend.
  int shown = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::vector<std::pair<double, double>> pts;
    for (auto [px, py] : lines[i].points)
      if (!((spec.log_x && px <= 0) || (spec.log_y && py <= 0))) pts.emplace_back(x.pixel(px), y.pixel(py));
    if (pts.empty()) continue;
    const char* colour = palette[i % (sizeof palette / sizeof *palette)];
    svg << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"1.8\" points=\"";
    for (auto [px, py] : pts) svg << px << ',' << py << ' ';
    svg << "\"/>\n";
    for (auto [px, py] : pts)
      svg << "<circle cx=\"" << px << "\" cy=\"" << py << "\" r=\"2.8\" fill=\"" << colour << "\"/>\n";
    const double ly = top + 8 + 18 * shown++;
    svg << "<line x1=\"" << (width - right + 12) << "\" y1=\"" << ly << "\" x2=\"" << (width - right + 36) << "\" y2=\""
        << ly << "\" stroke=\"" << colour << "\" stroke-width=\"2\"/>\n<text x=\"" << (width - right + 42) << "\" y=\""
        << (ly + 4) << "\">" << escape(lines[i].name) << "</text>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace artiplan::experiments
