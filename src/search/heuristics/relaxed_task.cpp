#include "search/heuristics/relaxed_task.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

namespace artiplan::search::heuristics {

namespace {

void sort_unique(std::vector<PropId>& props) {
  std::sort(props.begin(), props.end());
  props.erase(std::unique(props.begin(), props.end()), props.end());
}

std::uint32_t narrow(std::size_t value) {
  if (value >= no_id) throw std::length_error("relaxed task too large for 32-bit ids");
  return static_cast<std::uint32_t>(value);
}

}  // namespace

RelaxedTask::RelaxedTask(const task::Task& task, bool unit_costs, bool share_effects) : num_facts_(task.num_facts()) {
  const std::size_t num_ops = task.num_operators();

  // Which facts occur negatively (outside derived ones) decides which neg/none propositions exist.
  std::vector<PropId> neg_prop_of(num_facts_, no_id);
  std::vector<PropId> none_prop_of(task.num_variables(), no_id);
  auto note_negatives = [&](std::span<const task::Literal> literals) {
    for (const task::Literal& l : literals)
      if (!l.positive && !task.fact(l.fact).derived) neg_prop_of[l.fact] = 0;
  };
  for (task::OperatorId o = 0; o < num_ops; ++o) {
    const task::OperatorView view = task.op(o);
    note_negatives(view.precondition);
    for (std::uint32_t i = 0; i < view.num_effects; ++i) note_negatives(task.effect(view.first_effect + i).condition);
  }
  for (task::AxiomId a = 0; a < task.num_axioms(); ++a) note_negatives(task.axiom(a).body);
  note_negatives(task.goal());

  std::size_t next = num_facts_;
  for (task::FactId f = 0; f < num_facts_; ++f) {
    if (neg_prop_of[f] == no_id) continue;
    const task::VariableId v = task.fact(f).variable;
    if (task.variable(v).has_none_value && none_prop_of[v] == no_id) {
      none_prop_of[v] = narrow(next++);
      const auto begin = narrow(none_facts_.size());
      for (task::FactId g : task.variable(v).facts) none_facts_.push_back(g);
      none_props_.push_back({none_prop_of[v], begin, narrow(none_facts_.size())});
    }
  }
  for (task::FactId f = 0; f < num_facts_; ++f) {
    if (neg_prop_of[f] == no_id) continue;
    neg_prop_of[f] = narrow(next++);
    neg_props_.push_back({neg_prop_of[f], f});
  }
  // Groups of operators with conditional effects (see the header): identical effect lists and equal costs when
  // sharing, one operator each otherwise.
  costs_.resize(num_ops);
  for (task::OperatorId o = 0; o < num_ops; ++o)
    costs_[o] = unit_costs ? 1 : std::max<std::int64_t>(0, task.op(o).cost);
  std::vector<std::uint32_t> group_of(num_ops, no_id);
  std::vector<task::OperatorId> group_representative;
  std::map<std::vector<std::uint32_t>, std::uint32_t> group_by_effects;
  std::vector<std::uint32_t> key;
  for (task::OperatorId o = 0; o < num_ops; ++o) {
    const task::OperatorView view = task.op(o);
    if (view.num_effects == 0) continue;
    if (share_effects) {
      key.assign({static_cast<std::uint32_t>(costs_[o]), static_cast<std::uint32_t>(costs_[o] >> 32)});
      // Value maps: operators with equal lists share one stored list, so its position identifies it.
      key.push_back(narrow(view.value_maps.size()));
      if (!view.value_maps.empty()) {
        const auto position = static_cast<std::uint64_t>(view.value_maps.data() - task.op(0).value_maps.data());
        key.push_back(static_cast<std::uint32_t>(position));
        key.push_back(static_cast<std::uint32_t>(position >> 32));
      }
      for (std::uint32_t i = 0; i < view.num_explicit_effects; ++i) {
        const task::ConditionalEffectView effect = task.effect(view.first_effect + i);
        key.push_back(narrow(effect.condition.size()));
        for (const task::Literal& l : effect.condition) key.push_back(l.fact * 2U + (l.positive ? 1U : 0U));
        key.push_back(narrow(effect.add.size()));
        key.insert(key.end(), effect.add.begin(), effect.add.end());
        key.push_back(narrow(effect.del.size()));
        key.insert(key.end(), effect.del.begin(), effect.del.end());
      }
      const auto [found, fresh] = group_by_effects.emplace(key, narrow(group_representative.size()));
      if (fresh) group_representative.push_back(o);
      group_of[o] = found->second;
    } else {
      group_of[o] = narrow(group_representative.size());
      group_representative.push_back(o);
    }
  }
  const std::size_t first_token = next;
  next += group_representative.size();
  true_ = narrow(next++);
  goal_ = narrow(next++);
  num_props_ = next;
  is_token_.assign(num_props_, 0);
  for (std::size_t g = 0; g < group_representative.size(); ++g) is_token_[first_token + g] = 1;

  auto map_literals = [&](std::span<const task::Literal> literals, std::vector<PropId>& out) {
    for (const task::Literal& l : literals) {
      if (l.positive)
        out.push_back(l.fact);
      else if (neg_prop_of[l.fact] != no_id)
        out.push_back(neg_prop_of[l.fact]);  // a negative derived literal is dropped: true in the relaxation
    }
  };
  // A rule that deletes a fact of v and adds none of v's facts may leave v without a value: none(v).
  auto add_none_effects = [&](std::span<const task::FactId> del, std::span<const task::FactId> adds,
                              std::vector<PropId>& out) {
    for (task::FactId d : del) {
      const task::VariableId v = task.fact(d).variable;
      if (none_prop_of[v] == no_id) continue;
      auto same_variable = [&](task::FactId a) { return task.fact(a).variable == v; };
      if (std::none_of(adds.begin(), adds.end(), same_variable)) out.push_back(none_prop_of[v]);
    }
  };

  std::vector<PropId> pre, add;
  for (task::OperatorId o = 0; o < num_ops; ++o) {
    const task::OperatorView view = task.op(o);
    pre.clear();
    map_literals(view.precondition, pre);
    if (view.num_effects > 0) add_rule(pre, {narrow(first_token + group_of[o])}, o, no_id);
    add.assign(view.add.begin(), view.add.end());
    add_none_effects(view.del, view.add, add);
    if (!add.empty()) add_rule(pre, add, o, o);
  }
  for (std::size_t g = 0; g < group_representative.size(); ++g) {
    const task::OperatorView view = task.op(group_representative[g]);
    for (std::uint32_t i = 0; i < view.num_effects; ++i) {
      const task::ConditionalEffectView effect = task.effect(view.first_effect + i);
      pre.assign(1, narrow(first_token + g));
      map_literals(effect.condition, pre);
      add.assign(effect.add.begin(), effect.add.end());
      add_none_effects(effect.del, effect.add, add);
      if (!add.empty()) add_rule(pre, add, no_id, group_representative[g]);
    }
  }
  for (const NegProp& neg : neg_props_) {
    const task::Variable& variable = task.variable(task.fact(neg.fact).variable);
    for (task::FactId g : variable.facts)
      if (g != neg.fact) add_rule({g}, {neg.prop}, no_id, no_id);
    if (variable.has_none_value) add_rule({none_prop_of[task.fact(neg.fact).variable]}, {neg.prop}, no_id, no_id);
  }
  for (task::AxiomId a = 0; a < task.num_axioms(); ++a) {
    const task::AxiomView axiom = task.axiom(a);
    pre.clear();
    map_literals(axiom.body, pre);
    add_rule(pre, {axiom.head}, no_id, no_id);
  }
  pre.clear();
  map_literals(task.goal(), pre);
  add_rule(pre, {goal_}, no_id, no_id);
  build_indexes();
}

RuleId RelaxedTask::add_rule(std::vector<PropId> pre, std::vector<PropId> add, std::uint32_t owner,
                             std::uint32_t cost_operator) {
  if (pre.empty()) pre.push_back(true_);
  sort_unique(pre);
  sort_unique(add);
  Rule rule{};
  rule.pre_begin = narrow(pre_.size());
  pre_.insert(pre_.end(), pre.begin(), pre.end());
  rule.pre_end = narrow(pre_.size());
  rule.add_begin = narrow(add_.size());
  add_.insert(add_.end(), add.begin(), add.end());
  rule.add_end = narrow(add_.size());
  rule.owner = owner;
  rule.cost_operator = cost_operator;
  rules_.push_back(rule);
  return narrow(rules_.size() - 1);
}

void RelaxedTask::build_indexes() {
  const std::size_t num_rules = rules_.size();
  pre_counts_.resize(num_rules);
  consumer_begin_.assign(num_props_ + 1, 0);
  achiever_begin_.assign(num_props_ + 1, 0);
  for (RuleId r = 0; r < num_rules; ++r) {
    pre_counts_[r] = rules_[r].pre_end - rules_[r].pre_begin;
    for (PropId p : preconditions(r)) ++consumer_begin_[p + 1];
    for (PropId p : effects(r)) ++achiever_begin_[p + 1];
  }
  for (std::size_t p = 0; p < num_props_; ++p) {
    consumer_begin_[p + 1] += consumer_begin_[p];
    achiever_begin_[p + 1] += achiever_begin_[p];
  }
  consumers_.resize(consumer_begin_.back());
  achievers_.resize(achiever_begin_.back());
  std::vector<std::uint32_t> fill_consumer(consumer_begin_.begin(), consumer_begin_.end() - 1);
  std::vector<std::uint32_t> fill_achiever(achiever_begin_.begin(), achiever_begin_.end() - 1);
  for (RuleId r = 0; r < num_rules; ++r) {
    for (PropId p : preconditions(r)) consumers_[fill_consumer[p]++] = r;
    for (PropId p : effects(r)) achievers_[fill_achiever[p]++] = r;
  }
}

void RelaxedTask::holding_props(std::span<const task::FactId> true_facts, std::vector<std::uint8_t>& marks,
                                std::vector<PropId>& out) const {
  out.clear();
  out.push_back(true_);
  for (task::FactId f : true_facts) {
    if (marks[f]) continue;  // listed twice
    marks[f] = 1;
    out.push_back(f);
  }
  for (const NegProp& neg : neg_props_)
    if (!marks[neg.fact]) out.push_back(neg.prop);
  for (const NoneProp& none : none_props_) {
    bool empty = true;
    for (std::uint32_t i = none.facts_begin; i < none.facts_end && empty; ++i) empty = !marks[none_facts_[i]];
    if (empty) out.push_back(none.prop);
  }
  for (task::FactId f : true_facts) marks[f] = 0;
}

}  // namespace artiplan::search::heuristics
