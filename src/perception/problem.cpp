#include "artiplan/perception/problem.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace artiplan::perception {

std::vector<int> goal_steps_from_angles(const std::vector<double>& absolute_deg, std::size_t links,
                                        int granularity_deg) {
  if (absolute_deg.size() != links)
    throw std::invalid_argument("the goal gives " + std::to_string(absolute_deg.size()) + " angles for " +
                                std::to_string(links) + " links");
  const Discretised discrete = discretise(absolute_deg, granularity_deg);
  for (std::size_t i = 0; i < links; ++i)
    if (std::abs(discrete.deviation_deg[i]) > 1e-6) {
      std::ostringstream message;
      message << "goal angle " << absolute_deg[i] << " of link l" << i + 1 << " is not a multiple of the granularity "
              << granularity_deg;
      throw std::invalid_argument(message.str());
    }
  return discrete.steps;
}

articulated::ProblemSpec problem_spec(const Perception& initial, const std::vector<int>& goal_absolute_steps,
                                      const std::string& name) {
  if (goal_absolute_steps.size() != initial.links.size())
    throw std::invalid_argument("the goal has " + std::to_string(goal_absolute_steps.size()) + " links, the image " +
                                std::to_string(initial.links.size()));
  articulated::ProblemSpec spec;
  spec.name = name;
  spec.joints = initial.links.size();
  spec.granularity_deg = initial.granularity_deg;
  spec.initial_steps = initial.configuration_steps;
  spec.goal_steps = goal_absolute_steps;
  spec.header_comment = "initial state perceived from AprilTags (" +
                        std::string(articulated::to_string(initial.model)) + " model reading)\n" +
                        format_link_table(initial);
  for (const Issue& issue : initial.issues) spec.header_comment += "warning: " + issue.message + "\n";
  return spec;
}

std::string perceived_problem(const Perception& initial, const std::vector<int>& goal_absolute_steps,
                              const std::string& name) {
  return articulated::encode_problem(initial.model, problem_spec(initial, goal_absolute_steps, name));
}

}  // namespace artiplan::perception
