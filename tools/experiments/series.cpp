#include "series.hpp"

#include <stdexcept>

namespace artiplan::experiments {

using articulated::Model;

namespace {

void add_line(std::vector<InstanceSpec>& out, const std::string& series, Model model, int delta,
              const std::vector<std::size_t>& sizes, int instances) {
  for (std::size_t joints : sizes)
    for (int k = 0; k < instances; ++k) {
      // Seeds depend on the instance only (not on the series), so the same object appears in every series.
      const std::uint64_t seed = joints * 1000 + static_cast<std::uint64_t>(delta) * 10 + static_cast<std::uint64_t>(k);
      out.push_back(InstanceSpec{series, model, joints, delta, k, seed});
    }
}

std::vector<std::size_t> range(std::size_t from, std::size_t to) {
  std::vector<std::size_t> sizes;
  for (std::size_t n = from; n <= to; ++n) sizes.push_back(n);
  return sizes;
}

}  // namespace

const std::vector<std::string>& series_names() {
  static const std::vector<std::string> names{"fig6", "fig7", "basic", "large"};
  return names;
}

std::vector<InstanceSpec> series_instances(const std::string& series, int instances) {
  std::vector<InstanceSpec> out;
  if (series == "fig6") {
    add_line(out, series, Model::conditional, 90, range(3, 20), instances);
  } else if (series == "fig7") {
    for (int delta : {90, 60, 30}) add_line(out, series, Model::conditional, delta, {5, 10, 15, 20}, instances);
  } else if (series == "basic") {
    add_line(out, series, Model::basic, 90, range(3, 20), instances);
    for (int delta : {60, 30}) add_line(out, series, Model::basic, delta, {5, 10, 15, 20}, instances);
  } else if (series == "large") {
    add_line(out, series, Model::basic, 90, {50, 100, 200, 1000}, instances);
    add_line(out, series, Model::basic, 30, {50, 100, 200, 1000}, instances);
    add_line(out, series, Model::conditional, 90, {50, 100, 200}, instances);
  } else {
    throw std::invalid_argument("unknown series '" + series + "' (fig6, fig7, basic, large)");
  }
  return out;
}

}  // namespace artiplan::experiments
