#pragma once
// Fact landmarks of a task and their orderings, found on the delete relaxation in the manner of Richter,
// Helmert and Westphal (AAAI 2008): back-chaining from the goals through the shared preconditions of each
// landmark's possible first achievers, with conditional effects treated as "effect operators" whose
// precondition is the operator's precondition plus the effect's condition. A landmark is a fact that every plan
// makes true at some point (or that holds initially). A disjunctive landmark is a set of 2 to 4 facts of one
// predicate of which every plan makes one true: when a landmark's first achievers share no precondition but each
// needs one fact of a predicate (pathways' goal steps, each needing one of two complexes), that set is one,
// ordered greedy-necessarily before it (the RHW procedure, as in Fast Downward's lm_rhw).
//
// Orderings (A before B):
//  - greedy-necessary: A holds in the state where B is first made true, in every plan (A is a shared
//    precondition of B's possible first achievers);
//  - natural: B cannot be reached in the relaxation without reaching A first;
//  - reasonable: achieving A after B would destroy B (A and B are values of one variable, or every achiever
//    of A deletes B), and B is a goal or a sibling of A below a common landmark.
// Cycles (which only reasonable and natural orderings may create) are broken by dropping the weakest edges.

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "artiplan/task/task.hpp"

namespace artiplan::search::landmarks {

enum class OrderingKind : std::uint8_t { greedy_necessary, natural, reasonable };

struct Ordering {
  std::uint32_t from = 0;  ///< landmark index, before
  std::uint32_t to = 0;    ///< landmark index, after
  OrderingKind kind = OrderingKind::natural;
};

/// An operator (or one of its conditional effects) that makes a landmark true.
struct Achiever {
  task::OperatorId op = 0;
  std::uint32_t effect = no_effect;  ///< the conditional effect (task EffectId), or no_effect: unconditional
  static constexpr std::uint32_t no_effect = 0xFFFFFFFFU;
};

struct Landmark {
  task::FactId fact = 0;            ///< the fact; of a disjunctive landmark, the first of `facts`
  std::vector<task::FactId> facts;  ///< the landmark holds when one of these holds (increasing)
  bool goal = false;
  bool initially_true = false;
  std::vector<Achiever> achievers;      ///< every achiever in the task (operators only; axioms are left out)
  std::int64_t min_cost = 0;            ///< cheapest achiever's cost (0 for a derived fact)
  std::vector<std::uint32_t> parents;   ///< orderings into it (indices into orderings())
  std::vector<std::uint32_t> children;  ///< orderings out of it
  [[nodiscard]] bool disjunctive() const { return facts.size() > 1; }
};

class LandmarkGraph {
 public:
  /// Finds the landmarks. `stop` (may be empty) is asked between two explorations; once it answers true the
  /// generation ends early with the landmarks found so far (still landmarks, with sound orderings).
  explicit LandmarkGraph(const task::Task& task, bool unit_costs = true, const std::function<bool()>& stop = {});

  [[nodiscard]] std::size_t size() const { return landmarks_.size(); }
  [[nodiscard]] const Landmark& landmark(std::uint32_t i) const { return landmarks_[i]; }
  [[nodiscard]] std::span<const Ordering> orderings() const { return orderings_; }
  /// The simple landmark of a fact, or no_landmark.
  [[nodiscard]] std::uint32_t of_fact(task::FactId fact) const { return of_fact_[fact]; }
  [[nodiscard]] bool has_ordering(std::uint32_t from, std::uint32_t to, OrderingKind kind) const;
  /// Whether generation was cut short by `stop`.
  [[nodiscard]] bool truncated() const { return truncated_; }
  /// True when a landmark cannot be reached even in the relaxation: the task has no plan.
  [[nodiscard]] bool unreachable_landmark() const { return unreachable_; }
  [[nodiscard]] std::size_t memory_bytes() const;

  static constexpr std::uint32_t no_landmark = 0xFFFFFFFFU;

 private:
  std::vector<Landmark> landmarks_;
  std::vector<Ordering> orderings_;
  std::vector<std::uint32_t> of_fact_;
  bool truncated_ = false;
  bool unreachable_ = false;
};

}  // namespace artiplan::search::landmarks
