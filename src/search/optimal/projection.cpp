#include "search/optimal/projection.hpp"

#include <algorithm>
#include <queue>
#include <tuple>
#include <unordered_map>

namespace artiplan::search::optimal {

using detail::CompiledTask;
using detail::Condition;
using detail::Range;

EffectIndex::EffectIndex(const CompiledTask& task)
    : writers(task.domain_size.size()), shifts_sorted(task.operators.size(), false) {
  std::vector<std::uint32_t> touched;
  for (std::uint32_t o = 0; o < task.operators.size(); ++o) {
    const detail::CompiledOperator& op = task.operators[o];
    shifts_sorted[o] = std::is_sorted(task.shifts.begin() + op.shifts.begin, task.shifts.begin() + op.shifts.end,
                                      [](const detail::Shift& a, const detail::Shift& b) { return a.var < b.var; });
    if (!op.satisfiable) continue;
    touched.clear();
    for (const detail::Assignment& a : task.atom_span(op.del)) touched.push_back(a.var);
    for (const detail::Assignment& a : task.atom_span(op.add)) touched.push_back(a.var);
    for (std::uint32_t s = op.shifts.begin; s < op.shifts.end; ++s) touched.push_back(task.shifts[s].var);
    for (std::uint32_t e = op.effects.begin; e < op.effects.end; ++e) {
      for (const detail::Assignment& a : task.atom_span(task.effects[e].del)) touched.push_back(a.var);
      for (const detail::Assignment& a : task.atom_span(task.effects[e].add)) touched.push_back(a.var);
    }
    std::sort(touched.begin(), touched.end());
    touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
    for (std::uint32_t v : touched) writers[v].push_back(o);
  }
}

namespace {

struct LocalCondition {
  std::uint32_t local = 0;
  std::uint32_t value = 0;
  bool equal = true;
};

/// A delete or an add on a pattern variable, with the part of its condition that the pattern can read.
struct Write {
  std::uint32_t local = 0;
  std::uint32_t value = 0;
  bool add = false;
  bool uncertain = false;  // the condition also reads variables outside the pattern
  std::uint32_t cond_begin = 0, cond_end = 0;
};

/// One operator as the pattern sees it. Writes hold the deletes first, then the adds in the order in which
/// the task applies them (unconditional ones, then conditional effects in order), so that replaying them
/// reproduces the task's "deletes first, then adds, last add wins".
struct ProjectedOperator {
  std::vector<LocalCondition> precondition;
  std::vector<LocalCondition> conditions;
  std::vector<Write> writes;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> shifts;  // (local, offset into the task's shift table)
};

class Projector {
 public:
  Projector(const CompiledTask& task, const EffectIndex& index, const std::vector<std::uint32_t>& pattern)
      : task_(task), index_(index), pattern_(pattern) {}

  [[nodiscard]] int local(std::uint32_t var) const {
    for (std::size_t i = 0; i < pattern_.size(); ++i)
      if (pattern_[i] == var) return static_cast<int>(i);
    return -1;
  }

  ProjectedOperator project(std::uint32_t o) const {
    const detail::CompiledOperator& op = task_.operators[o];
    ProjectedOperator p;
    for (const Condition& c : task_.span(op.precondition))
      if (const int l = local(c.var); l >= 0)
        p.precondition.push_back({static_cast<std::uint32_t>(l), c.value, c.equal});
    std::sort(p.precondition.begin(), p.precondition.end(), [](const LocalCondition& a, const LocalCondition& b) {
      return std::tie(a.local, a.value, a.equal) < std::tie(b.local, b.value, b.equal);
    });
    auto push_writes = [&](Range atoms, bool add, bool uncertain, std::uint32_t cb, std::uint32_t ce) {
      for (const detail::Assignment& a : task_.atom_span(atoms))
        if (const int l = local(a.var); l >= 0)
          p.writes.push_back({static_cast<std::uint32_t>(l), a.value, add, uncertain, cb, ce});
    };
    // Each conditional effect's readable condition, once.
    struct EffectCondition {
      std::uint32_t begin, end;
      bool uncertain;
    };
    std::vector<EffectCondition> effect_conditions;
    for (std::uint32_t e = op.effects.begin; e < op.effects.end; ++e) {
      EffectCondition ec{static_cast<std::uint32_t>(p.conditions.size()), 0, false};
      for (const Condition& c : task_.span(task_.effects[e].condition)) {
        if (const int l = local(c.var); l >= 0)
          p.conditions.push_back({static_cast<std::uint32_t>(l), c.value, c.equal});
        else
          ec.uncertain = true;
      }
      ec.end = static_cast<std::uint32_t>(p.conditions.size());
      effect_conditions.push_back(ec);
    }
    push_writes(op.del, false, false, 0, 0);
    for (std::uint32_t e = op.effects.begin; e < op.effects.end; ++e) {
      const EffectCondition& ec = effect_conditions[e - op.effects.begin];
      push_writes(task_.effects[e].del, false, ec.uncertain, ec.begin, ec.end);
    }
    push_writes(op.add, true, false, 0, 0);
    for (std::uint32_t e = op.effects.begin; e < op.effects.end; ++e) {
      const EffectCondition& ec = effect_conditions[e - op.effects.begin];
      push_writes(task_.effects[e].add, true, ec.uncertain, ec.begin, ec.end);
    }
    // Shifts sorted by variable: look up each pattern variable; otherwise look at every shift.
    const auto first = task_.shifts.begin() + op.shifts.begin, last = task_.shifts.begin() + op.shifts.end;
    if (!index_.shifts_sorted[o]) {
      for (auto it = first; it != last; ++it)
        if (const int l = local(it->var); l >= 0) p.shifts.emplace_back(static_cast<std::uint32_t>(l), it->table);
      std::sort(p.shifts.begin(), p.shifts.end());
    } else {
      for (std::uint32_t l = 0; l < pattern_.size(); ++l) {
        const auto it = std::lower_bound(first, last, pattern_[l],
                                         [](const detail::Shift& shift, std::uint32_t var) { return shift.var < var; });
        if (it != last && it->var == pattern_[l]) p.shifts.emplace_back(l, it->table);
      }
    }
    return p;
  }

  /// Everything that determines the operator's abstract transitions, as a key for grouping operators.
  std::vector<std::uint32_t> signature(const ProjectedOperator& p) const {
    std::vector<std::uint32_t> key;
    key.push_back(static_cast<std::uint32_t>(p.precondition.size()));
    for (const LocalCondition& c : p.precondition) key.insert(key.end(), {c.local, c.value, c.equal ? 1U : 0U});
    key.push_back(static_cast<std::uint32_t>(p.writes.size()));
    for (const Write& w : p.writes) {
      key.insert(key.end(), {w.local, w.value, w.add ? 1U : 0U, w.uncertain ? 1U : 0U, w.cond_end - w.cond_begin});
      for (std::uint32_t i = w.cond_begin; i < w.cond_end; ++i) {
        const LocalCondition& c = p.conditions[i];
        key.insert(key.end(), {c.local, c.value, c.equal ? 1U : 0U});
      }
    }
    key.push_back(static_cast<std::uint32_t>(p.shifts.size()));
    for (const auto& [l, table] : p.shifts) {
      key.push_back(l);
      const std::uint32_t size = task_.domain_size[pattern_[l]];
      key.insert(key.end(), task_.shift_table.begin() + table, task_.shift_table.begin() + table + size);
    }
    return key;
  }

  /// The values a pattern variable can take after the operator, from its value `x` in `values` (the state).
  void outcomes(const ProjectedOperator& p, std::uint32_t l, const std::vector<std::uint32_t>& values,
                std::vector<std::uint32_t>& out) const {
    out.clear();
    const std::uint32_t var = pattern_[l];
    const std::uint32_t x = values[l];
    for (const auto& [sl, table] : p.shifts)
      if (sl == l) {
        out.push_back(task_.shift_table[table + x]);
        return;
      }
    auto holds = [&](const Write& w) {
      for (std::uint32_t i = w.cond_begin; i < w.cond_end; ++i) {
        const LocalCondition& c = p.conditions[i];
        if ((values[c.local] == c.value) != c.equal) return false;
      }
      return true;
    };
    std::vector<const Write*>& fired = fired_;  // in order; the uncertain ones flagged in maybe
    std::vector<bool>& maybe = maybe_;
    fired.clear();
    maybe.clear();
    for (const Write& w : p.writes)
      if (w.local == l && holds(w)) {
        fired.push_back(&w);
        maybe.push_back(w.uncertain);
      }
    const std::size_t num_maybe = static_cast<std::size_t>(std::count(maybe.begin(), maybe.end(), true));
    const bool has_none = task_.none_value[var] < task_.domain_size[var];
    if (num_maybe > 10) {  // too many combinations: any value (an over-approximation, still admissible)
      for (std::uint32_t v = 0; v < task_.domain_size[var]; ++v) out.push_back(v);
      return;
    }
    for (std::uint32_t mask = 0; mask < (1U << num_maybe); ++mask) {
      std::uint32_t value = x;
      std::size_t bit = 0;
      for (std::size_t i = 0; i < fired.size(); ++i) {
        if (maybe[i] && ((mask >> bit++) & 1U) == 0) continue;
        const Write& w = *fired[i];
        if (w.add)
          value = w.value;
        else if (x == w.value && has_none)
          value = task_.none_value[var];
      }
      if (std::find(out.begin(), out.end(), value) == out.end()) out.push_back(value);
    }
  }

 private:
  const CompiledTask& task_;
  const EffectIndex& index_;
  const std::vector<std::uint32_t>& pattern_;
  mutable std::vector<const Write*> fired_;  // scratch of outcomes()
  mutable std::vector<bool> maybe_;
};

struct SignatureHash {
  std::size_t operator()(const std::vector<std::uint32_t>& key) const {
    std::uint64_t h = 1469598103934665603ULL;  // FNV-1a over the words
    for (std::uint32_t w : key) h = (h ^ w) * 1099511628211ULL;
    return static_cast<std::size_t>(h);
  }
};

}  // namespace

Projection::Projection(const CompiledTask& task, const EffectIndex& index, std::vector<std::uint32_t> pattern)
    : pattern_(std::move(pattern)) {
  std::sort(pattern_.begin(), pattern_.end());
  const std::size_t k = pattern_.size();
  multiplier_.resize(k);
  for (std::size_t i = 0; i < k; ++i) {
    multiplier_[i] = num_states_;
    num_states_ *= task.domain_size[pattern_[i]];
  }
  // Every abstract state's values, decoded once (labels x states lookups follow).
  std::vector<std::uint32_t> decoded(static_cast<std::size_t>(num_states_) * k);
  for (std::uint32_t s = 0; s < num_states_; ++s)
    for (std::size_t i = 0; i < k; ++i) decoded[s * k + i] = (s / multiplier_[i]) % task.domain_size[pattern_[i]];
  std::vector<std::uint32_t> values(k);
  auto decode = [&](std::uint32_t s) {
    std::copy_n(decoded.begin() + static_cast<std::ptrdiff_t>(s * k), k, values.begin());
  };
  Projector projector(task, index, pattern_);

  for (std::uint32_t s = 0; s < num_states_; ++s) {
    decode(s);
    bool goal = true;
    for (const Condition& c : task.goal)
      if (const int l = projector.local(c.var); l >= 0 && (values[l] == c.value) != c.equal) goal = false;
    if (goal) goal_states_.push_back(s);
  }

  std::vector<std::uint32_t> relevant;
  for (std::uint32_t v : pattern_) relevant.insert(relevant.end(), index.writers[v].begin(), index.writers[v].end());
  std::sort(relevant.begin(), relevant.end());
  relevant.erase(std::unique(relevant.begin(), relevant.end()), relevant.end());

  std::unordered_map<std::vector<std::uint32_t>, std::uint32_t, SignatureHash> label_of;
  std::vector<ProjectedOperator> representative;
  std::vector<std::vector<std::uint32_t>> ops_of_label;
  for (std::uint32_t o : relevant) {
    ProjectedOperator p = projector.project(o);
    auto [it, inserted] = label_of.emplace(projector.signature(p), static_cast<std::uint32_t>(representative.size()));
    if (inserted) {
      representative.push_back(std::move(p));
      ops_of_label.emplace_back();
    }
    ops_of_label[it->second].push_back(o);
  }
  for (const auto& ops : ops_of_label) {
    label_ops_.insert(label_ops_.end(), ops.begin(), ops.end());
    label_ops_begin_.push_back(static_cast<std::uint32_t>(label_ops_.size()));
  }

  struct Transition {
    std::uint32_t target, source, label;
  };
  std::vector<Transition> transitions;
  std::vector<std::vector<std::uint32_t>> choice(k);
  std::vector<std::size_t> pick(k, 0);
  for (std::uint32_t label = 0; label < representative.size(); ++label) {
    const ProjectedOperator& p = representative[label];
    for (std::uint32_t s = 0; s < num_states_; ++s) {
      const std::uint32_t* row = decoded.data() + static_cast<std::size_t>(s) * k;
      bool applicable = true;
      for (const LocalCondition& c : p.precondition) applicable = applicable && (row[c.local] == c.value) == c.equal;
      if (!applicable) continue;
      decode(s);
      for (std::uint32_t l = 0; l < k; ++l) projector.outcomes(p, l, values, choice[l]);
      // Every combination of the variables' outcomes (one combination when every effect is determined).
      std::fill(pick.begin(), pick.end(), 0);
      while (true) {
        std::uint32_t t = 0;
        for (std::size_t i = 0; i < k; ++i) t += choice[i][pick[i]] * multiplier_[i];
        if (t != s) transitions.push_back({t, s, label});
        std::size_t i = 0;
        while (i < k && ++pick[i] == choice[i].size()) pick[i++] = 0;
        if (i == k) break;
      }
    }
  }
  std::sort(transitions.begin(), transitions.end(), [](const Transition& a, const Transition& b) {
    return std::tie(a.target, a.source, a.label) < std::tie(b.target, b.source, b.label);
  });
  transitions.erase(std::unique(transitions.begin(), transitions.end(),
                                [](const Transition& a, const Transition& b) {
                                  return a.target == b.target && a.source == b.source && a.label == b.label;
                                }),
                    transitions.end());
  target_begin_.assign(num_states_ + 1, 0);
  sources_.reserve(transitions.size());
  labels_.reserve(transitions.size());
  for (const Transition& t : transitions) {
    ++target_begin_[t.target + 1];
    sources_.push_back(t.source);
    labels_.push_back(t.label);
  }
  for (std::uint32_t s = 0; s < num_states_; ++s) target_begin_[s + 1] += target_begin_[s];
}

std::vector<std::int64_t> Projection::distances(const std::vector<std::int64_t>& operator_cost) const {
  std::vector<std::int64_t> label_cost(num_labels(), infinity);
  for (std::uint32_t l = 0; l < num_labels(); ++l)
    for (std::uint32_t i = label_ops_begin_[l]; i < label_ops_begin_[l + 1]; ++i)
      label_cost[l] = std::min(label_cost[l], operator_cost[label_ops_[i]]);
  std::vector<std::int64_t> h(num_states_, infinity);
  using Item = std::pair<std::int64_t, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  for (std::uint32_t g : goal_states_) {
    h[g] = 0;
    open.emplace(0, g);
  }
  while (!open.empty()) {
    const auto [d, t] = open.top();
    open.pop();
    if (d > h[t]) continue;
    for (std::uint32_t i = target_begin_[t]; i < target_begin_[t + 1]; ++i) {
      const std::int64_t nd = d + label_cost[labels_[i]];
      if (nd < h[sources_[i]]) {
        h[sources_[i]] = nd;
        open.emplace(nd, sources_[i]);
      }
    }
  }
  return h;
}

void Projection::subtract_saturated_costs(const std::vector<std::int64_t>& h,
                                          std::vector<std::int64_t>& remaining) const {
  std::vector<std::int64_t> saturated(num_labels(), 0);
  for (std::uint32_t t = 0; t < num_states_; ++t) {
    if (h[t] == infinity) continue;  // h(s) - infinity: no requirement
    for (std::uint32_t i = target_begin_[t]; i < target_begin_[t + 1]; ++i) {
      const std::int64_t hs = h[sources_[i]];
      if (hs != infinity) saturated[labels_[i]] = std::max(saturated[labels_[i]], hs - h[t]);
    }
  }
  for (std::uint32_t l = 0; l < num_labels(); ++l)
    for (std::uint32_t i = label_ops_begin_[l]; i < label_ops_begin_[l + 1]; ++i)
      remaining[label_ops_[i]] -= saturated[l];
}

std::size_t Projection::memory_bytes() const {
  return sizeof(*this) + (pattern_.size() + multiplier_.size() + goal_states_.size() + label_ops_begin_.size() +
                          label_ops_.size() + target_begin_.size() + sources_.size() + labels_.size()) *
                             sizeof(std::uint32_t);
}

}  // namespace artiplan::search::optimal
