#pragma once
// A minimal line-plot writer (SVG by hand: no plotting library is assumed on the machine).

#include <string>
#include <vector>

namespace artiplan::experiments {

struct PlotLine {
  std::string name;
  std::vector<std::pair<double, double>> points;  ///< (x, y), drawn in order
};

struct PlotSpec {
  std::string title;
  std::string x_label;
  std::string y_label;
  bool log_x = false;
  bool log_y = false;
};

/// The SVG text of the plot; lines without points are left out of the legend too.
std::string line_plot_svg(const PlotSpec& spec, const std::vector<PlotLine>& lines);

}  // namespace artiplan::experiments
