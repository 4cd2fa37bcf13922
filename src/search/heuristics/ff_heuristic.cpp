// hFF: a relaxed plan extracted from the hadd best supporters, its cost counting each operator once however
// many of its rules (unconditional part, conditional effects) the plan uses. Also reports preferred operators
// and the facts the relaxed plan adds.

#include <algorithm>

#include "search/heuristics/factories.hpp"
#include "search/heuristics/relaxation_heuristic.hpp"

namespace artiplan::search::heuristics {

namespace {

class FFHeuristic final : public RelaxationHeuristic {
 public:
  FFHeuristic(const task::Task& task, bool unit_costs)
      : RelaxationHeuristic(task, unit_costs, /*share_effects=*/true),
        prop_marked_(relaxed_.num_props()),
        rule_marked_(relaxed_.num_rules()),
        operator_marked_(relaxed_.num_operators()),
        preferred_marked_(relaxed_.num_operators()),
        fact_added_(relaxed_.num_facts()),
        token_fireable_(relaxed_.num_props()) {
    fireable_tokens_.reserve(relaxed_.num_props());
    open_.reserve(relaxed_.num_props());
    marked_props_.reserve(relaxed_.num_props());
    plan_rules_.reserve(relaxed_.num_rules());
    plan_operators_.reserve(relaxed_.num_operators());
    preferred_.reserve(relaxed_.num_operators());
    plan_facts_.reserve(relaxed_.num_facts());
  }

  std::int64_t evaluate(std::span<const task::FactId> true_facts) override {
    clear_last_plan();
    load_state(true_facts);
    if (exploration_.run(holding_, relaxed_.operator_costs(), Combine::sum) == unreached) return dead_end;
    const std::int64_t cost = extract_plan();
    collect_preferred_and_facts();
    return cost;
  }
  [[nodiscard]] std::span<const task::OperatorId> preferred_operators() const override { return preferred_; }
  [[nodiscard]] std::span<const task::FactId> relaxed_plan_facts() const override { return plan_facts_; }
  [[nodiscard]] bool admissible() const override { return false; }

 private:
  // Walks back from the goal through best supporters; every rule met is in the relaxed plan.
  std::int64_t extract_plan() {
    std::int64_t cost = 0;
    const std::span<const std::int64_t> costs = relaxed_.operator_costs();
    mark_prop(relaxed_.goal_prop());
    while (!open_.empty()) {
      const PropId p = open_.back();
      open_.pop_back();
      const RuleId r = exploration_.supporter(p);
      if (r == no_id || rule_marked_[r]) continue;  // holds in the state, or its supporter is already planned
      rule_marked_[r] = 1;
      plan_rules_.push_back(r);
      const std::uint32_t owner = relaxed_.owner(r);
      if (owner != no_id && !operator_marked_[owner]) {
        operator_marked_[owner] = 1;
        plan_operators_.push_back(owner);
        cost += costs[owner];
      }
      for (PropId q : relaxed_.preconditions(r)) mark_prop(q);
    }
    return cost;
  }

  void mark_prop(PropId p) {
    if (prop_marked_[p]) return;
    prop_marked_[p] = 1;
    marked_props_.push_back(p);
    open_.push_back(p);
  }

  // Held in the evaluated state: reached at cost 0 without a supporter.
  [[nodiscard]] bool holds_in_state(PropId p) const {
    return exploration_.supporter(p) == no_id && exploration_.cost(p) == 0;
  }

  // Preferred: an operator with a planned rule whose preconditions hold now; for its token rule (the way to its
  // conditional effects), one of the planned effect rules on that token must also have its condition holding.
  void collect_preferred_and_facts() {
    for (RuleId r : plan_rules_) {
      if (relaxed_.owner(r) != no_id) continue;
      const auto pre = relaxed_.preconditions(r);
      PropId token = no_id;
      bool rest_holds = true;
      for (PropId q : pre) {
        if (relaxed_.is_token(q))
          token = q;
        else
          rest_holds = rest_holds && holds_in_state(q);
      }
      if (token != no_id && rest_holds && !token_fireable_[token]) {
        token_fireable_[token] = 1;
        fireable_tokens_.push_back(token);
      }
    }
    for (RuleId r : plan_rules_) {
      const std::uint32_t owner = relaxed_.owner(r);
      if (owner != no_id && !preferred_marked_[owner]) {
        const auto pre = relaxed_.preconditions(r);
        const auto eff = relaxed_.effects(r);
        const bool via_token = eff.size() == 1 && relaxed_.is_token(eff[0]);
        if (std::all_of(pre.begin(), pre.end(), [&](PropId q) { return holds_in_state(q); }) &&
            (!via_token || token_fireable_[eff[0]])) {
          preferred_marked_[owner] = 1;
          preferred_.push_back(owner);
        }
      }
      for (PropId q : relaxed_.effects(r)) {
        if (q >= relaxed_.num_facts() || fact_added_[q] || holds_in_state(q)) continue;
        fact_added_[q] = 1;
        plan_facts_.push_back(q);
      }
    }
    std::sort(preferred_.begin(), preferred_.end());
    std::sort(plan_facts_.begin(), plan_facts_.end());
  }

  void clear_last_plan() {
    for (PropId p : marked_props_) prop_marked_[p] = 0;
    for (RuleId r : plan_rules_) rule_marked_[r] = 0;
    for (task::OperatorId o : plan_operators_) operator_marked_[o] = 0;
    for (task::OperatorId o : preferred_) preferred_marked_[o] = 0;
    for (task::FactId f : plan_facts_) fact_added_[f] = 0;
    for (PropId p : fireable_tokens_) token_fireable_[p] = 0;
    fireable_tokens_.clear();
    marked_props_.clear();
    plan_rules_.clear();
    plan_operators_.clear();
    preferred_.clear();
    plan_facts_.clear();
  }

  std::vector<std::uint8_t> prop_marked_, rule_marked_, operator_marked_, preferred_marked_, fact_added_;
  std::vector<PropId> open_, marked_props_;
  std::vector<RuleId> plan_rules_;
  std::vector<task::OperatorId> plan_operators_, preferred_;
  std::vector<task::FactId> plan_facts_;
  std::vector<std::uint8_t> token_fireable_;
  std::vector<PropId> fireable_tokens_;
};

}  // namespace

std::unique_ptr<Heuristic> make_ff(const task::Task& task, bool unit_costs) {
  return std::make_unique<FFHeuristic>(task, unit_costs);
}

}  // namespace artiplan::search::heuristics
