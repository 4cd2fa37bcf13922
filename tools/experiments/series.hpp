#pragma once
// The experiment series: which instances (model, joints, granularity, seed) each one runs.

#include <cstdint>
#include <string>
#include <vector>

#include "artiplan/articulated/encoding.hpp"

namespace artiplan::experiments {

struct InstanceSpec {
  std::string series;  ///< "fig6", "fig7", "basic", "large"
  articulated::Model model = articulated::Model::conditional;
  std::size_t joints = 0;
  int granularity_deg = 90;
  int instance = 0;  ///< 0-based index among the instances of one size
  std::uint64_t seed = 0;
};

/// Every instance of the named series (instances_per_size of each size), smallest objects first within a
/// (model, granularity) line, so that an engine that fails on a size can be skipped on the larger ones.
std::vector<InstanceSpec> series_instances(const std::string& series, int instances_per_size);

/// The series names series_instances accepts.
const std::vector<std::string>& series_names();

}  // namespace artiplan::experiments
