#pragma once
// Heuristics over a grounded Task.

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "artiplan/task/task.hpp"

namespace artiplan::search {

class Heuristic {
 public:
  static constexpr std::int64_t dead_end = std::numeric_limits<std::int64_t>::max();
  virtual ~Heuristic() = default;
  /// Estimates the cost to the goal from the state in which exactly `true_facts` hold (derived facts included).
  /// Returns dead_end when the goal is unreachable even in the relaxation.
  virtual std::int64_t evaluate(std::span<const task::FactId> true_facts) = 0;
  /// Operators the last evaluate() marks as preferred (helpful actions); empty if the heuristic has none.
  [[nodiscard]] virtual std::span<const task::OperatorId> preferred_operators() const { return {}; }
  /// Whether the estimate never exceeds the true cost (for A*).
  [[nodiscard]] virtual bool admissible() const = 0;
  /// The fact ids in the last relaxed plan's supporting set, or nothing (for BFWS novelty partitions).
  [[nodiscard]] virtual std::span<const task::FactId> relaxed_plan_facts() const { return {}; }

  /// Lets a long evaluate() give up: `stop` is asked every few thousand steps of the computation (it should be
  /// cheap, e.g. a clock read against a deadline); once it answers true, evaluate() returns at once with a
  /// meaningless value and interrupted() is true until the next evaluate(). An empty function (the default)
  /// never interrupts. The engines install one that watches their time limit.
  void set_interrupt(std::function<bool()> stop) { interrupt_.stop = std::move(stop); }
  /// Whether the last evaluate() was cut short by the interrupt (its value must then be ignored).
  [[nodiscard]] bool interrupted() const { return interrupt_.fired; }

  /// The interrupt as the implementations see it: poll() in their inner loops, reset() when evaluate() starts.
  struct Interrupt {
    std::function<bool()> stop;
    bool fired = false;
    std::uint32_t countdown = 0;
    static constexpr std::uint32_t period = 1024;
    void reset() {
      fired = false;
      countdown = 0;
    }
    /// True once `stop` has answered true; asks it on every period-th call.
    bool poll() {
      if (fired) return true;
      if (!stop || countdown-- != 0) return false;
      countdown = period - 1;
      fired = stop();
      return fired;
    }
  };

 protected:
  Interrupt interrupt_;
};

/// "ff", "add", "max", "lmcut", "goalcount", "blind", "scp" (pattern databases with saturated cost partitioning).
/// Costs: `unit_costs` treats every operator as cost 1 (for plan-length search), otherwise operator costs are
/// used. Returns nullptr for an unknown name.
std::unique_ptr<Heuristic> make_heuristic(const std::string& name, const task::Task& task, bool unit_costs = false);
std::vector<std::string> heuristic_names();

}  // namespace artiplan::search
