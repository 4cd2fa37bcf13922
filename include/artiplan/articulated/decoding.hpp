#pragma once
// Reading articulated-object problems and plans back into physical terms.

#include <string>
#include <vector>

#include "artiplan/articulated/encoding.hpp"
#include "artiplan/articulated/object.hpp"
#include "artiplan/pddl/ast.hpp"
#include "artiplan/plan/plan_file.hpp"

namespace artiplan::articulated {

struct DecodedProblem {
  Model model = Model::basic;
  int granularity_deg = 90;
  std::size_t joints = 0;
  std::vector<double> initial_absolute;  ///< degrees, l1..ln
  std::vector<double> goal_absolute;     ///< degrees, l1..ln (a joint the goal leaves free keeps its initial value)

  // The problem's object names, so that plans can be read back.
  // Left empty (a hand-made DecodedProblem), the generator's names l0..ln, j1..jn, d0, dδ, ... are assumed.
  std::vector<std::string> link_names;   ///< l0 (the hidden link) .. ln
  std::vector<std::string> joint_names;  ///< j1 .. jn
  std::vector<std::string> angle_names;  ///< angle_names[k] is the object for k·δ degrees
};

/// Recognises an articulated-object problem of either model; throws std::invalid_argument saying why not.
DecodedProblem decode_problem(const pddl::Domain& domain, const pddl::Problem& problem);

struct DecodedStep {
  plan::PlanStep action;                ///< the step as the plan wrote it
  Rotation rotation;                    ///< the physical rotation the step performs
  std::vector<double> absolute_after;   ///< orientations of l1..ln after the step
};

/// The physical rotations of a plan; throws std::invalid_argument naming the step that is not a rotation.
std::vector<DecodedStep> decode_plan(const DecodedProblem& problem, const plan::Plan& plan);

/// The minimum number of δ-rotations between two configurations: per joint, the shorter way round on the
/// relative angle.
std::size_t optimal_plan_length(const std::vector<double>& initial_absolute, const std::vector<double>& goal_absolute,
                                int granularity_deg);


/// The configuration a planner state describes: `atoms` are ground atoms as printed, "(angle-joint d90 j1)"
/// (other atoms are ignored). Returns the absolute orientations of l1..ln in degrees; throws
/// std::invalid_argument when a joint has no angle, or two.
std::vector<double> decode_state(const DecodedProblem& problem, const std::vector<std::string>& atoms);

}  // namespace artiplan::articulated
