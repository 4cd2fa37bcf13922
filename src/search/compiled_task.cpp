#include "search/compiled_task.hpp"

#include <algorithm>
#include <map>

namespace artiplan::search::detail {

namespace {

std::uint32_t to_u32(std::size_t n) {
  return static_cast<std::uint32_t>(n);
}

/// False when two conditions in [begin, end) cannot hold together.
bool consistent(std::span<const Condition> conditions) {
  for (std::size_t i = 0; i < conditions.size(); ++i)
    for (std::size_t j = i + 1; j < conditions.size(); ++j) {
      const Condition& a = conditions[i];
      const Condition& b = conditions[j];
      if (a.var != b.var) continue;
      if (a.equal && b.equal && a.value != b.value) return false;
      if (a.equal != b.equal && a.value == b.value) return false;
    }
  return true;
}

}  // namespace

Condition CompiledTask::to_condition(const task::Literal& literal) const {
  const task::FactInfo& info = task.fact(literal.fact);
  if (literal.positive) return {info.variable, info.value, true};
  if (domain_size[info.variable] == 2) return {info.variable, 1U - info.value, true};
  return {info.variable, info.value, false};
}

CompiledTask::CompiledTask(const task::Task& t) : task(t) {
  const std::size_t num_vars = task.num_variables();
  domain_size.resize(num_vars);
  none_value.resize(num_vars);
  atom_offset.resize(num_vars);
  for (std::size_t v = 0; v < num_vars; ++v) {
    const task::Variable& var = task.variable(static_cast<task::VariableId>(v));
    domain_size[v] = var.domain_size();
    none_value[v] = var.has_none_value ? var.none_value() : var.domain_size();
    atom_offset[v] = num_atoms;
    num_atoms += domain_size[v];
  }
  layout = StateLayout(domain_size);
  atom_fact.assign(num_atoms, no_fact);
  for (std::size_t v = 0; v < num_vars; ++v) {
    const std::vector<task::FactId>& facts = task.variable(static_cast<task::VariableId>(v)).facts;
    for (std::size_t i = 0; i < facts.size(); ++i) atom_fact[atom_offset[v] + i] = facts[i];
  }

  auto atom_of = [&](task::FactId f) {
    const task::FactInfo& info = task.fact(f);
    return Assignment{info.variable, info.value};
  };
  auto push_atoms = [&](std::span<const task::FactId> facts) {
    Range r{to_u32(atoms.size()), 0};
    for (task::FactId f : facts) atoms.push_back(atom_of(f));
    r.end = to_u32(atoms.size());
    return r;
  };

  // ---- operators
  operators.resize(task.num_operators());
  std::vector<Condition> scratch;
  std::vector<bool> blocked(num_vars, false);
  std::vector<std::uint32_t> blocked_list;
  std::vector<std::uint32_t> table_of_map(task.num_value_maps(), UINT32_MAX);  // offset into shift_table
  std::vector<std::uint32_t> changes_of_map(task.num_value_maps(), 0);         // values it changes
  for (task::ValueMapId m = 0; m < task.num_value_maps(); ++m) {
    const std::span<const std::uint32_t> to = task.value_map(m);
    for (std::uint32_t a = 0; a < to.size(); ++a) changes_of_map[m] += to[a] != a ? 1U : 0U;
  }
  std::map<const task::ValueMapEffect*, Range> shared_shifts;  // by the task's list: operators that share it
  auto table_offset = [&](task::ValueMapId m) {
    if (table_of_map[m] == UINT32_MAX) {
      table_of_map[m] = to_u32(shift_table.size());
      const std::span<const std::uint32_t> to = task.value_map(m);
      shift_table.insert(shift_table.end(), to.begin(), to.end());
    }
    return table_of_map[m];
  };
  for (task::OperatorId o = 0; o < task.num_operators(); ++o) {
    const task::OperatorView view = task.op(o);
    CompiledOperator& op = operators[o];
    op.cost = view.cost;

    scratch.clear();
    for (const task::Literal& l : view.precondition) scratch.push_back(to_condition(l));
    op.satisfiable = consistent(scratch);
    // Equalities first, then inequalities (the successor generator checks only the latter after its tree).
    std::stable_partition(scratch.begin(), scratch.end(), [](const Condition& c) { return c.equal; });
    scratch.erase(std::unique(scratch.begin(), scratch.end(),
                              [](const Condition& a, const Condition& b) {
                                return a.var == b.var && a.value == b.value && a.equal == b.equal;
                              }),
                  scratch.end());
    op.precondition.begin = to_u32(conditions.size());
    std::uint32_t first_inequality = 0;
    for (const Condition& c : scratch) {
      if (c.equal) ++first_inequality;
      conditions.push_back(c);
    }
    op.precondition.end = to_u32(conditions.size());
    op.inequality = {op.precondition.begin + first_inequality, op.precondition.end};

    op.del = push_atoms(view.del);
    op.add = push_atoms(view.add);

    // Variables touched by anything other than a shift candidate cannot be shifted.
    for (std::uint32_t v : blocked_list) blocked[v] = false;
    blocked_list.clear();
    auto block = [&](task::FactId f) {
      const std::uint32_t v = task.fact(f).variable;
      if (!blocked[v]) blocked_list.push_back(v);
      blocked[v] = true;
    };
    for (task::FactId f : view.add) block(f);
    for (task::FactId f : view.del) block(f);
    std::map<std::uint32_t, std::vector<task::EffectId>> candidates;  // ordered: deterministic layout
    std::vector<task::EffectId> general;
    auto classify = [&](task::EffectId e) {
      const task::ConditionalEffectView effect = task.effect(e);
      bool candidate = false;
      if (effect.condition.size() == 1 && effect.add.size() == 1 && effect.del.size() == 1) {
        const Condition c = to_condition(effect.condition[0]);
        const Assignment added = atom_of(effect.add[0]);
        const Assignment deleted = atom_of(effect.del[0]);
        candidate = c.equal && c.var == added.var && deleted.var == c.var && deleted.value == c.value;
        if (candidate) candidates[c.var].push_back(e);
      }
      if (!candidate) {
        general.push_back(e);
        for (task::FactId f : effect.add) block(f);
        for (task::FactId f : effect.del) block(f);
      }
    };
    for (task::EffectId e = view.first_effect; e < view.first_effect + view.num_explicit_effects; ++e) classify(e);

    // A value map is a shift as it stands when nothing else of the operator writes its variable; otherwise it
    // goes through the path above as the conditional effects it stands for.
    const std::span<const task::ValueMapEffect> maps = view.value_maps;
    bool all_native = true;
    std::vector<std::uint32_t> expanded_vars;
    for (std::size_t i = 0; i < maps.size(); ++i) {
      const std::uint32_t var = maps[i].variable;
      const bool repeated =
          (i > 0 && maps[i - 1].variable == var) || (i + 1 < maps.size() && maps[i + 1].variable == var);
      if (repeated || blocked[var] || candidates.count(var) != 0) expanded_vars.push_back(var);
    }
    if (!expanded_vars.empty()) {
      all_native = false;
      std::sort(expanded_vars.begin(), expanded_vars.end());
      for (task::EffectId e = view.first_effect + view.num_explicit_effects; e < view.first_effect + view.num_effects;
           ++e)
        if (std::binary_search(expanded_vars.begin(), expanded_vars.end(), task.fact(task.effect(e).del[0]).variable))
          classify(e);
    }
    auto native = [&](std::uint32_t var) {
      return all_native || !std::binary_search(expanded_vars.begin(), expanded_vars.end(), var);
    };
    // Operators with one list of maps and nothing else to shift share one range of shifts.
    const bool shareable = candidates.empty() && !maps.empty() && all_native;
    const auto found = shareable ? shared_shifts.find(maps.data()) : shared_shifts.end();
    for (const task::ValueMapEffect& m : maps) {
      if (!native(m.variable)) continue;
      ++num_shift_groups;
      num_shifted_effects += changes_of_map[m.map];
    }
    if (found != shared_shifts.end()) {
      op.shifts = found->second;
    } else {
      op.shifts.begin = to_u32(shifts.size());
      for (const task::ValueMapEffect& m : maps)
        if (native(m.variable)) shifts.push_back({m.variable, table_offset(m.map)});
      for (auto& [var, list] : candidates) {
        std::vector<std::uint32_t> table(domain_size[var]);
        std::vector<bool> mapped(domain_size[var], false);
        bool ok = !blocked[var];
        for (std::uint32_t v = 0; v < table.size(); ++v) table[v] = v;
        for (task::EffectId e : list) {
          const task::ConditionalEffectView effect = task.effect(e);
          const std::uint32_t from = task.fact(effect.del[0]).value;
          if (mapped[from]) ok = false;  // two effects for one value: leave them to the general path
          mapped[from] = true;
          table[from] = task.fact(effect.add[0]).value;
        }
        if (!ok) {
          general.insert(general.end(), list.begin(), list.end());
          continue;
        }
        shifts.push_back({var, to_u32(shift_table.size())});
        shift_table.insert(shift_table.end(), table.begin(), table.end());
        ++num_shift_groups;
        num_shifted_effects += list.size();
      }
      op.shifts.end = to_u32(shifts.size());
      if (shareable) shared_shifts.emplace(maps.data(), op.shifts);
    }

    std::sort(general.begin(), general.end());
    op.effects.begin = to_u32(effects.size());
    for (task::EffectId e : general) {
      const task::ConditionalEffectView effect = task.effect(e);
      CompiledEffect compiled;
      compiled.condition.begin = to_u32(conditions.size());
      for (const task::Literal& l : effect.condition) conditions.push_back(to_condition(l));
      compiled.condition.end = to_u32(conditions.size());
      if (!consistent(span(compiled.condition))) {  // can never fire
        conditions.resize(compiled.condition.begin);
        continue;
      }
      compiled.del = push_atoms(effect.del);
      compiled.add = push_atoms(effect.add);
      effects.push_back(compiled);
    }
    op.effects.end = to_u32(effects.size());
  }

  // ---- axioms, by layer
  std::vector<task::AxiomId> order(task.num_axioms());
  for (task::AxiomId a = 0; a < order.size(); ++a) order[a] = a;
  std::stable_sort(order.begin(), order.end(),
                   [&](task::AxiomId a, task::AxiomId b) { return task.axiom(a).layer < task.axiom(b).layer; });
  axiom_layers.assign(task.num_axiom_layers(), Range{});
  for (task::AxiomId a : order) {
    const task::AxiomView view = task.axiom(a);
    CompiledAxiom compiled;
    compiled.body.begin = to_u32(conditions.size());
    for (const task::Literal& l : view.body) conditions.push_back(to_condition(l));
    compiled.body.end = to_u32(conditions.size());
    compiled.head = atom_of(view.head);
    Range& layer = axiom_layers[view.layer];
    if (layer.empty()) layer.begin = to_u32(axioms.size());
    axioms.push_back(compiled);
    layer.end = to_u32(axioms.size());
  }
  for (std::uint32_t v = 0; v < num_vars; ++v) {
    if (!task.variable(v).derived) continue;
    derived_vars.push_back(v);
    derived_default.push_back(none_value[v] < domain_size[v] ? none_value[v] : 0U);
  }

  // ---- goal and initial state (derived variables are filled in by the axiom evaluator)
  for (const task::Literal& l : task.goal()) goal.push_back(to_condition(l));
  refresh_initial_state();
}

void CompiledTask::refresh_initial_state() {
  initial_state.assign(layout.words(), 0);
  for (std::uint32_t v = 0; v < domain_size.size(); ++v)
    layout.set(initial_state.data(), v, none_value[v] < domain_size[v] ? none_value[v] : 0U);
  for (task::FactId f : task.initial_facts()) {
    const task::FactInfo& info = task.fact(f);
    layout.set(initial_state.data(), info.variable, info.value);
  }
}

}  // namespace artiplan::search::detail
