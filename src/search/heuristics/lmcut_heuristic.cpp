// LM-cut (Helmert & Domshlak 2009) on the relaxed task with conditional effects as rules that share their
// operator's cost: a cut is a set of *operators* (those with a rule crossing from the before-goal zone into the
// goal zone), and reducing an operator's cost reduces every one of its rules. See docs/heuristics.md for why
// this stays admissible.

#include <algorithm>

#include "search/heuristics/factories.hpp"
#include "search/heuristics/relaxation_heuristic.hpp"

namespace artiplan::search::heuristics {

namespace {

class LmCutHeuristic final : public RelaxationHeuristic {
 public:
  LmCutHeuristic(const task::Task& task, bool unit_costs)
      : RelaxationHeuristic(task, unit_costs, /*share_effects=*/false),
        costs_(relaxed_.num_operators()),
        zone_(relaxed_.num_props()),
        in_cut_(relaxed_.num_operators()) {
    stack_.reserve(relaxed_.num_props());
    zoned_.reserve(relaxed_.num_props());
    cut_.reserve(relaxed_.num_operators());
  }

  std::int64_t evaluate(std::span<const task::FactId> true_facts) override {
    load_state(true_facts);
    // The justification graph must hold every rule the state can fire, not only those settled before the goal:
    // a rule left out could carry a relaxed plan around the cut.
    const std::span<const std::int64_t> base = relaxed_.operator_costs();
    std::copy(base.begin(), base.end(), costs_.begin());
    std::int64_t goal_cost = exploration_.run(holding_, costs_, Combine::max, /*stop_at_goal=*/false);
    if (interrupt_.fired) return 0;
    if (goal_cost == unreached) return dead_end;
    const std::int64_t hmax = goal_cost;
    std::int64_t total = 0;
    while (goal_cost > 0) {
      mark_goal_zone();
      find_cut();
      std::int64_t cut_cost = unreached;
      for (task::OperatorId o : cut_) cut_cost = std::min(cut_cost, costs_[o]);
      total += cut_cost;
      for (task::OperatorId o : cut_) {
        costs_[o] -= cut_cost;
        in_cut_[o] = 0;
      }
      clear_zones();
      goal_cost = exploration_.run(holding_, costs_, Combine::max, /*stop_at_goal=*/false);
      if (interrupt_.fired) return 0;  // the cuts so far are a valid lower bound, but the caller ignores it
    }
    // With conditional effects the cuts can sum to less than hmax (an operator that must be applied twice is
    // paid once); both bounds are admissible, so take the larger.
    return std::max(total, hmax);
  }
  [[nodiscard]] bool admissible() const override { return true; }

 private:
  enum Zone : std::uint8_t { unknown = 0, goal_zone = 1, before_goal_zone = 2 };

  // The goal zone: propositions from which the goal is reached through 0-cost justification edges
  // (pcf(r) -> effect of r, for every fired rule r).
  void mark_goal_zone() {
    push_zone(relaxed_.goal_prop(), goal_zone);
    while (!stack_.empty()) {
      const PropId q = stack_.back();
      stack_.pop_back();
      for (RuleId r : relaxed_.achievers(q)) {
        if (!exploration_.fired(r) || exploration_.rule_cost(r, costs_) != 0) continue;
        const PropId p = exploration_.pcf(r);
        if (zone_[p] == unknown) push_zone(p, goal_zone);
      }
    }
  }

  // The before-goal zone: what the state reaches through justification edges without entering the goal
  // zone. Rules whose edge leaves it into the goal zone put their operator into the cut.
  void find_cut() {
    cut_.clear();
    for (PropId p : holding_)
      if (zone_[p] == unknown) push_zone(p, before_goal_zone);
    while (!stack_.empty()) {
      const PropId p = stack_.back();
      stack_.pop_back();
      for (RuleId r : relaxed_.consumers(p)) {
        if (!exploration_.fired(r) || exploration_.pcf(r) != p) continue;
        for (PropId q : relaxed_.effects(r)) {
          if (zone_[q] == goal_zone) {
            const std::uint32_t payer = relaxed_.cost_operator(r);  // a 0-cost edge never enters the goal zone
            if (payer != no_id && !in_cut_[payer]) {
              in_cut_[payer] = 1;
              cut_.push_back(payer);
            }
          } else if (zone_[q] == unknown) {
            push_zone(q, before_goal_zone);
          }
        }
      }
    }
  }

  void push_zone(PropId p, Zone zone) {
    zone_[p] = zone;
    zoned_.push_back(p);
    stack_.push_back(p);
  }

  void clear_zones() {
    for (PropId p : zoned_) zone_[p] = unknown;
    zoned_.clear();
  }

  std::vector<std::int64_t> costs_;
  std::vector<std::uint8_t> zone_;
  std::vector<std::uint8_t> in_cut_;
  std::vector<PropId> stack_, zoned_;
  std::vector<task::OperatorId> cut_;
};

}  // namespace

std::unique_ptr<Heuristic> make_lmcut(const task::Task& task, bool unit_costs) {
  return std::make_unique<LmCutHeuristic>(task, unit_costs);
}

}  // namespace artiplan::search::heuristics
