// hFF: a relaxed plan extracted from the hadd best supporters. With conditional effects one operator may have to
// be applied several times even in the relaxation (an effect whose condition another of its effects makes
// true), so the plan is layered: a rule's level is one more than the deepest level among the rules that
// support its preconditions, and an operator costs once per distinct level at which the plan uses it. Applying
// the operators level by level is a valid relaxed plan, so the value is that plan's cost (without conditional
// effects: the usual count of distinct operators). Also reports preferred operators and the facts the relaxed
// plan adds.

#include <algorithm>

#include "search/heuristics/factories.hpp"
#include "search/heuristics/relaxation_heuristic.hpp"

namespace artiplan::search::heuristics {

namespace {

class FFHeuristic final : public RelaxationHeuristic {
 public:
  explicit FFHeuristic(std::shared_ptr<const RelaxedTask> relaxed)
      : RelaxationHeuristic(std::move(relaxed)),
        prop_marked_(relaxed_.num_props()),
        rule_marked_(relaxed_.num_rules()),
        operator_marked_(relaxed_.num_operators()),
        preferred_marked_(relaxed_.num_operators()),
        fact_added_(relaxed_.num_facts()),
        token_fireable_(relaxed_.num_props()),
        chosen_(relaxed_.num_props(), no_id),
        level_(relaxed_.num_props(), 0) {
    applications_.reserve(relaxed_.num_rules());
    fireable_tokens_.reserve(relaxed_.num_props());
    // The level walk may push a proposition once per planned rule that needs it.
    std::size_t precondition_entries = 0;
    for (std::uint32_t count : relaxed_.precondition_counts()) precondition_entries += count;
    open_.reserve(relaxed_.num_props() + precondition_entries);
    marked_props_.reserve(relaxed_.num_props());
    plan_rules_.reserve(relaxed_.num_rules());
    plan_operators_.reserve(relaxed_.num_operators());
    preferred_.reserve(relaxed_.num_operators());
    plan_facts_.reserve(relaxed_.num_facts());
  }

  std::int64_t evaluate(std::span<const task::FactId> true_facts) override {
    clear_last_plan();
    load_state(true_facts);
    if (exploration_.run(holding_, relaxed_.operator_costs(), Combine::sum) == unreached)
      return interrupt_.fired ? 0 : dead_end;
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
    mark_prop(relaxed_.goal_prop());
    while (!open_.empty()) {
      const PropId p = open_.back();
      open_.pop_back();
      const RuleId r = choose_supporter(p);
      chosen_[p] = r;
      if (r == no_id || rule_marked_[r]) continue;  // holds in the state, or its supporter is already planned
      rule_marked_[r] = 1;
      plan_rules_.push_back(r);
      const std::uint32_t op = operator_behind(r);
      if (op != no_id && !operator_marked_[op]) {
        operator_marked_[op] = 1;
        plan_operators_.push_back(op);
      }
      const auto pre = relaxed_.preconditions(r);
      for (auto q = pre.rbegin(); q != pre.rend(); ++q) mark_prop(*q);  // depth first, in precondition order
    }
    return layered_cost();
  }

  [[nodiscard]] bool is_token_rule(RuleId r) const {
    const auto eff = relaxed_.effects(r);
    return eff.size() == 1 && relaxed_.is_token(eff[0]);
  }

  // A token rule only says that the operator's precondition holds: it is no application of its own.
  [[nodiscard]] std::int32_t rule_level(RuleId r) const {
    std::int32_t level = 0;
    for (PropId q : relaxed_.preconditions(r)) level = std::max(level, level_[q]);
    return is_token_rule(r) ? level : level + 1;
  }

  // Levels of the marked propositions in dependency order (iteratively: chains can be long), then one
  // application per (operator, level) of the planned rules that apply an operator.
  std::int64_t layered_cost() {
    constexpr std::int32_t unknown = -1, visiting = -2;
    for (PropId p : marked_props_) level_[p] = unknown;
    for (PropId root : marked_props_) {
      if (level_[root] != unknown) continue;
      open_.push_back(root);
      while (!open_.empty()) {
        const PropId p = open_.back();
        const RuleId r = chosen_[p];
        if (r == no_id) {
          level_[p] = 0;
          open_.pop_back();
        } else if (level_[p] == unknown) {
          level_[p] = visiting;
          for (PropId q : relaxed_.preconditions(r))
            if (level_[q] == unknown) open_.push_back(q);
        } else {
          if (level_[p] == visiting) {
            for (PropId q : relaxed_.preconditions(r))
              if (level_[q] < 0) level_[q] = 0;  // a 0-cost cycle: cut it
            level_[p] = rule_level(r);
          }
          open_.pop_back();
        }
      }
    }
    applications_.clear();
    for (RuleId r : plan_rules_) {
      if (is_token_rule(r)) continue;
      const std::uint32_t op = operator_behind(r);
      if (op != no_id) applications_.push_back({op, rule_level(r)});
    }
    std::sort(applications_.begin(), applications_.end());
    const auto end = std::unique(applications_.begin(), applications_.end());
    std::int64_t cost = 0;
    const std::span<const std::int64_t> costs = relaxed_.operator_costs();
    for (auto a = applications_.begin(); a != end; ++a) cost += costs[a->first];
    return cost;
  }

  // The operator a rule commits the plan to: its owner, or for a shared effect rule its token's supporter.
  [[nodiscard]] std::uint32_t operator_behind(RuleId r) const {
    if (relaxed_.owner(r) != no_id) return relaxed_.owner(r);
    for (PropId q : relaxed_.preconditions(r)) {
      if (!relaxed_.is_token(q)) continue;
      const RuleId token_rule = exploration_.supporter(q);
      return token_rule == no_id ? no_id : relaxed_.owner(token_rule);
    }
    return no_id;
  }

  // Among p's best supporters (equal hadd cost), one whose operator the plan already has: conditional effects
  // of an operator chosen for one subgoal then serve the others for free.
  [[nodiscard]] RuleId choose_supporter(PropId p) const {
    const RuleId best = exploration_.supporter(p);
    if (best == no_id || relaxed_.cost_operator(best) == no_id) return best;
    const std::uint32_t best_op = operator_behind(best);
    if (best_op != no_id && operator_marked_[best_op]) return best;
    const std::span<const std::int64_t> costs = relaxed_.operator_costs();
    for (RuleId r : relaxed_.achievers(p)) {
      if (r == best || !exploration_.fired(r) || exploration_.reach_cost(r, costs) != exploration_.cost(p)) continue;
      // Only rules whose preconditions are strictly cheaper than p: the supporters then stay acyclic.
      const auto pre = relaxed_.preconditions(r);
      if (!std::all_of(pre.begin(), pre.end(), [&](PropId q) { return exploration_.cost(q) < exploration_.cost(p); }))
        continue;
      const std::uint32_t op = operator_behind(r);
      if (op != no_id && operator_marked_[op]) return r;
    }
    return best;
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
  std::vector<RuleId> chosen_;       // the supporter extraction chose, per marked proposition
  std::vector<std::int32_t> level_;  // relaxed plan level, per marked proposition
  std::vector<std::pair<std::uint32_t, std::int32_t>> applications_;  // (operator, level)
};

}  // namespace

std::unique_ptr<Heuristic> make_ff(const task::Task& task, bool unit_costs) {
  return make_ff(std::make_shared<const RelaxedTask>(task, unit_costs, /*share_effects=*/true));
}

std::unique_ptr<Heuristic> make_ff(std::shared_ptr<const RelaxedTask> relaxed) {
  return std::make_unique<FFHeuristic>(std::move(relaxed));
}

}  // namespace artiplan::search::heuristics
