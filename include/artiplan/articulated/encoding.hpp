#pragma once
// Writing articulated-object problems in the paper's two PDDL models.

#include <cstddef>
#include <string>
#include <vector>

namespace artiplan::articulated {

enum class Model { basic, conditional };
const char* to_string(Model model);

/// A problem for an object of `joints` links at granularity `granularity_deg` (a divisor of 360).
/// Configurations are absolute link orientations in multiples of the granularity (value k means k·δ degrees).
struct ProblemSpec {
  std::string name = "articulated";
  std::size_t joints = 0;
  int granularity_deg = 90;
  std::vector<int> initial_steps;  ///< absolute orientation of l1..ln, in steps of δ
  std::vector<int> goal_steps;     ///< absolute orientation of l1..ln, in steps of δ
  std::string header_comment;      ///< written as ';' lines at the top (parameters, optimal plan length...)
};

/// The PDDL problem text for the bundled domain of `model` (see domain_path()).
std::string encode_problem(Model model, const ProblemSpec& spec);

/// Path of the bundled domain file of `model`, relative to the domains/ directory.
std::string domain_path(Model model);


/// Name of the angle object for `degrees` in generated problems: "d0", "d90", ...
std::string angle_object_name(int degrees);

/// 360/δ; throws std::invalid_argument unless `granularity_deg` divides 360 and is below 360.
int steps_per_turn(int granularity_deg);

}  // namespace artiplan::articulated
