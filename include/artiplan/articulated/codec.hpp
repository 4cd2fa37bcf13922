#pragma once
// The typed bridge between an articulated object and its planning task. The encoder makes the problem as an AST
// together with a Codec that knows what every name means: which object is which link, joint and angle, which
// atom holds which joint value. Bound to a grounded task, the codec maps configurations to facts and states back
// to configurations, and plan steps to rotations; nothing is read back out of a name.

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "artiplan/articulated/decoding.hpp"
#include "artiplan/articulated/encoding.hpp"
#include "artiplan/articulated/object.hpp"
#include "artiplan/pddl/ast.hpp"
#include "artiplan/search/search.hpp"
#include "artiplan/task/task.hpp"

namespace artiplan::articulated {

class Codec {
 public:
  /// The generator's names: links l0..ln, joints j1..jn, angles d0, dδ, ...
  Codec(Model model, std::size_t joints, int granularity_deg);

  [[nodiscard]] Model model() const { return model_; }
  [[nodiscard]] std::size_t joints() const { return joint_names_.size(); }
  [[nodiscard]] int granularity_deg() const { return granularity_deg_; }
  [[nodiscard]] int steps_per_turn() const { return static_cast<int>(angle_names_.size()); }
  [[nodiscard]] const std::string& link_name(std::size_t i) const { return link_names_[i]; }    ///< l0..ln
  [[nodiscard]] const std::string& joint_name(std::size_t i) const { return joint_names_[i]; }  ///< 0-based: j1 is 0
  [[nodiscard]] const std::string& angle_name(int steps) const;  ///< any integer, wrapped

  /// The value the model stores for each joint: absolute orientations (conditional) or joint angles (basic),
  /// in steps, from absolute link orientations in steps.
  [[nodiscard]] std::vector<int> joint_values(const std::vector<int>& absolute_steps) const;
  /// The atom "joint i has value k": (angle-joint <angle k> <joint i>).
  [[nodiscard]] pddl::Atom value_atom(std::size_t joint, int value_steps) const;

  /// The problem: objects, the static chain and angle cycle (and affected facts in the conditional model), the
  /// initial and goal configurations (absolute orientations of l1..ln in steps).
  [[nodiscard]] pddl::Problem problem(const std::string& name, const std::vector<int>& initial_absolute_steps,
                                      const std::vector<int>& goal_absolute_steps) const;

  /// The decoder's view of a problem between two configurations (for decode_plan and the optimum).
  [[nodiscard]] DecodedProblem decoded(const std::vector<int>& initial_absolute_steps,
                                       const std::vector<int>& goal_absolute_steps) const;

  /// Index lookups by object name (exact names as made here).
  [[nodiscard]] std::optional<std::size_t> joint_index(std::string_view name) const;
  [[nodiscard]] std::optional<int> angle_steps(std::string_view name) const;

  /// The codec bound to a grounded task of its problem: fact ↔ (joint, value) and operator → rotation.
  class Binding {
   public:
    /// The facts that hold in the configuration (absolute orientations in steps): one value fact per joint.
    /// Throws std::invalid_argument when the task has no fact for a value (it cannot represent that state).
    [[nodiscard]] std::vector<task::FactId> facts(const std::vector<int>& absolute_steps) const;
    /// The initial facts of the task with the joint values replaced by those of `absolute_steps`.
    [[nodiscard]] std::vector<task::FactId> initial_facts(const std::vector<int>& absolute_steps) const;
    /// Absolute orientations in degrees of the configuration a search state describes.
    [[nodiscard]] std::vector<double> absolute_deg(const search::StateView& state) const;
    /// The rotation an operator performs, if it is one.
    [[nodiscard]] std::optional<Rotation> rotation(task::OperatorId op) const;

   private:
    friend class Codec;
    struct ValueFact {
      task::FactId fact;
      std::size_t joint;
      int value;
    };
    const Codec* codec_ = nullptr;
    const task::Task* task_ = nullptr;
    std::vector<std::vector<std::optional<task::FactId>>> value_fact_;  // [joint][value]
    std::vector<ValueFact> value_facts_;
    std::vector<bool> is_value_fact_;
  };
  /// Matches the task's facts by their typed atoms (Task::atom). The codec and the task must outlive the binding.
  [[nodiscard]] Binding bind(const task::Task& task) const;

 private:
  Model model_;
  int granularity_deg_;
  std::vector<std::string> link_names_, joint_names_, angle_names_;
  std::unordered_map<std::string, std::size_t> joint_index_, link_index_;
  std::unordered_map<std::string, int> angle_index_;
};

}  // namespace artiplan::articulated
