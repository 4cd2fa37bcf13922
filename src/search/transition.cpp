#include "search/transition.hpp"

#include <cstring>

namespace artiplan::search::detail {

Transition::Transition(const CompiledTask& task) : task_(task) {
  if (task.axioms.empty()) return;
  counter_.resize(task.axioms.size());
  watch_begin_.assign(task.num_atoms + 1, 0);
  for (const CompiledAxiom& a : task.axioms)
    for (const Condition& c : task.span(a.body))
      if (c.equal) ++watch_begin_[task.atom_offset[c.var] + c.value + 1];
  for (std::size_t i = 1; i < watch_begin_.size(); ++i) watch_begin_[i] += watch_begin_[i - 1];
  watch_.resize(watch_begin_.back());
  std::vector<std::uint32_t> fill(watch_begin_.begin(), watch_begin_.end() - 1);
  for (std::uint32_t a = 0; a < task.axioms.size(); ++a)
    for (const Condition& c : task.span(task.axioms[a].body))
      if (c.equal) watch_[fill[task.atom_offset[c.var] + c.value]++] = a;
}

void Transition::apply(const Word* state, std::uint32_t o, Word* out) {
  const CompiledTask& t = task_;
  const StateLayout& layout = t.layout;
  const CompiledOperator& op = t.operators[o];
  std::memcpy(out, state, layout.words() * sizeof(Word));

  fired_.clear();
  for (std::uint32_t e = op.effects.begin; e < op.effects.end; ++e)
    if (t.satisfied(state, t.effects[e].condition)) fired_.push_back(e);

  // Deletes: a fact that held before becomes false (its variable takes "none" when it has one; otherwise an
  // add of the same operator gives the variable its new value).
  auto remove = [&](const Assignment& a) {
    if (layout.get(state, a.var) == a.value && t.none_value[a.var] < t.domain_size[a.var])
      layout.set(out, a.var, t.none_value[a.var]);
  };
  for (const Assignment& a : t.atom_span(op.del)) remove(a);
  for (std::uint32_t e : fired_)
    for (const Assignment& a : t.atom_span(t.effects[e].del)) remove(a);
  // Adds after deletes: an atom both added and deleted stays true.
  for (const Assignment& a : t.atom_span(op.add)) layout.set(out, a.var, a.value);
  for (std::uint32_t e : fired_)
    for (const Assignment& a : t.atom_span(t.effects[e].add)) layout.set(out, a.var, a.value);
  // Whole-variable shifts: one lookup per variable instead of one conditional effect per value.
  for (std::uint32_t s = op.shifts.begin; s < op.shifts.end; ++s) {
    const Shift& shift = t.shifts[s];
    layout.set(out, shift.var, t.shift_table[shift.table + layout.get(state, shift.var)]);
  }
  if (!t.axioms.empty()) evaluate_axioms(out);
}

void Transition::evaluate_axioms(Word* state) {
  const CompiledTask& t = task_;
  if (t.axioms.empty()) return;
  const StateLayout& layout = t.layout;
  for (std::size_t i = 0; i < t.derived_vars.size(); ++i) layout.set(state, t.derived_vars[i], t.derived_default[i]);
  for (const Range& layer : t.axiom_layers) {
    queue_.clear();
    for (std::uint32_t a = layer.begin; a < layer.end; ++a) {
      std::uint32_t unsatisfied = 0;
      for (const Condition& c : t.span(t.axioms[a].body)) unsatisfied += t.satisfied(state, c) ? 0U : 1U;
      counter_[a] = unsatisfied;
      if (unsatisfied == 0) queue_.push_back(a);
    }
    while (!queue_.empty()) {
      const Assignment head = t.axioms[queue_.back()].head;
      queue_.pop_back();
      if (layout.get(state, head.var) == head.value) continue;
      layout.set(state, head.var, head.value);
      const std::uint32_t atom = t.atom_offset[head.var] + head.value;
      for (std::uint32_t i = watch_begin_[atom]; i < watch_begin_[atom + 1]; ++i) {
        const std::uint32_t a = watch_[i];
        if (a < layer.begin || a >= layer.end) continue;  // lower layers are done; higher ones start afresh
        if (counter_[a] > 0 && --counter_[a] == 0) queue_.push_back(a);
      }
    }
  }
}

void Transition::initial_state(Word* out) {
  std::memcpy(out, task_.initial_state.data(), task_.layout.words() * sizeof(Word));
  evaluate_axioms(out);
}

}  // namespace artiplan::search::detail
