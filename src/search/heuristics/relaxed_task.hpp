#pragma once
// The delete relaxation of a Task as a flat graph of unary rules ("pre -> adds"), shared by hmax, hadd, hFF
// and LM-cut. Everything is in CSR arrays built once per heuristic; evaluating a state only reads them.
//
// Propositions: the task's facts first (prop id == fact id), then auxiliary ones:
//  - none(v):   variable v holds no fact (only for variables that some negative condition needs);
//  - neg(f):    fact f does not hold; reached from every other value of f's variable (a 0-cost rule each);
//  - token(G):  some operator of group G has its precondition satisfied. A group holds operators with
//               conditional effects; with `share_effects`, all operators of equal cost and identical lists of
//               conditional effects (in the articulated model: every rotation of one joint in one direction),
//               otherwise each such operator alone. The group's effect rules are built once, on its token.
//  - true:      holds in every state (the precondition of rules that have none);
//  - goal:      reached by one 0-cost rule whose preconditions are the goal literals.
// Rules: one per operator for its unconditional adds, carrying the operator's cost; a 0-cost rule per operator
// with conditional effects from its precondition to its group's token; one per conditional effect of a group
// (preconditions: the token plus the effect condition), carrying the group's cost; 0-cost rules for neg(f),
// the goal, and one per axiom (derived facts). A negative condition on a derived fact is dropped (true).
// Sharing is exact for hmax and hadd: min over o of (pre(o) (+) cond) + c equals (min over o of pre(o)) (+)
// cond + c when every o costs c. LM-cut reduces costs operator by operator, so it uses share_effects = false.

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "artiplan/task/task.hpp"

namespace artiplan::search::heuristics {

using PropId = std::uint32_t;
using RuleId = std::uint32_t;
inline constexpr std::uint32_t no_id = std::numeric_limits<std::uint32_t>::max();

class RelaxedTask {
 public:
  RelaxedTask(const task::Task& task, bool unit_costs, bool share_effects);

  [[nodiscard]] std::size_t num_props() const { return num_props_; }
  [[nodiscard]] std::size_t num_facts() const { return num_facts_; }
  [[nodiscard]] std::size_t num_rules() const { return rules_.size(); }
  [[nodiscard]] std::size_t num_operators() const { return costs_.size(); }

  [[nodiscard]] std::span<const PropId> preconditions(RuleId r) const {
    return {pre_.data() + rules_[r].pre_begin, rules_[r].pre_end - rules_[r].pre_begin};
  }
  [[nodiscard]] std::span<const PropId> effects(RuleId r) const {
    return {add_.data() + rules_[r].add_begin, rules_[r].add_end - rules_[r].add_begin};
  }
  /// The operator that the rule stands for in a relaxed plan (its unconditional rule, its token rule), or no_id.
  [[nodiscard]] std::uint32_t owner(RuleId r) const { return rules_[r].owner; }
  /// The operator whose cost the rule carries (for a shared effect rule: any operator of the group, all cost
  /// the same), or no_id for a 0-cost rule.
  [[nodiscard]] std::uint32_t cost_operator(RuleId r) const { return rules_[r].cost_operator; }
  /// Rules that have p among their preconditions.
  [[nodiscard]] std::span<const RuleId> consumers(PropId p) const {
    return {consumers_.data() + consumer_begin_[p], consumer_begin_[p + 1] - consumer_begin_[p]};
  }
  /// Rules that add p.
  [[nodiscard]] std::span<const RuleId> achievers(PropId p) const {
    return {achievers_.data() + achiever_begin_[p], achiever_begin_[p + 1] - achiever_begin_[p]};
  }
  [[nodiscard]] std::span<const std::uint32_t> precondition_counts() const { return pre_counts_; }

  /// Operator costs (1 each with unit costs; negative costs count as 0).
  [[nodiscard]] std::span<const std::int64_t> operator_costs() const { return costs_; }
  [[nodiscard]] PropId goal_prop() const { return goal_; }
  [[nodiscard]] PropId true_prop() const { return true_; }
  [[nodiscard]] bool is_token(PropId p) const { return is_token_[p] != 0; }

  /// The propositions that hold in the state where exactly `true_facts` hold: those facts, true, and the
  /// neg/none propositions the state satisfies. `marks` is scratch of num_facts() zero bytes, left zeroed.
  void holding_props(std::span<const task::FactId> true_facts, std::vector<std::uint8_t>& marks,
                     std::vector<PropId>& out) const;

 private:
  struct Rule {
    std::uint32_t pre_begin, pre_end;
    std::uint32_t add_begin, add_end;
    std::uint32_t owner;
    std::uint32_t cost_operator;
  };
  struct NoneProp {
    PropId prop;
    std::uint32_t facts_begin, facts_end;  // into none_facts_
  };
  struct NegProp {
    PropId prop;
    task::FactId fact;
  };

  RuleId add_rule(std::vector<PropId> pre, std::vector<PropId> add, std::uint32_t owner, std::uint32_t cost_operator);
  void build_indexes();

  std::size_t num_facts_ = 0;
  std::size_t num_props_ = 0;
  std::vector<Rule> rules_;
  std::vector<PropId> pre_;
  std::vector<PropId> add_;
  std::vector<std::uint32_t> pre_counts_;
  std::vector<std::uint32_t> consumer_begin_;
  std::vector<RuleId> consumers_;
  std::vector<std::uint32_t> achiever_begin_;
  std::vector<RuleId> achievers_;
  std::vector<std::int64_t> costs_;
  std::vector<std::uint8_t> is_token_;
  std::vector<NoneProp> none_props_;
  std::vector<task::FactId> none_facts_;
  std::vector<NegProp> neg_props_;
  PropId true_ = 0;
  PropId goal_ = 0;
};

}  // namespace artiplan::search::heuristics
