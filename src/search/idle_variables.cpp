#include "search/idle_variables.hpp"

#include <algorithm>
#include <set>
#include <span>

namespace artiplan::search::detail {

namespace {
constexpr std::uint32_t not_candidate = 0xFFFFFFFFU;
}  // namespace

IdleVariables::IdleVariables(const CompiledTask& task) : task_(task) {
  const auto num_vars = static_cast<std::uint32_t>(task.domain_size.size());
  if (!task.axioms.empty()) return;
  // Candidates: variables with a "none" value, outside the goal, read only as "= a real value".
  std::vector<std::uint8_t> candidate(num_vars, 0);
  for (std::uint32_t v = 0; v < num_vars; ++v) candidate[v] = task.none_value[v] < task.domain_size[v] ? 1 : 0;
  for (const Condition& c : task.goal) candidate[c.var] = 0;
  for (const Condition& c : task.conditions)
    if (!c.equal || c.value == task.none_value[c.var]) candidate[c.var] = 0;
  for (const Shift& s : task.shifts) candidate[s.var] = 0;
  std::vector<std::uint8_t> may_freeze(num_vars, 0);
  for (std::uint32_t v = 0; v < num_vars; ++v)
    may_freeze[v] = task.none_value[v] >= task.domain_size[v] && task.domain_size[v] > 1 ? 1 : 0;
  for (const Condition& c : task.goal) may_freeze[c.var] = 0;
  for (const Shift& s : task.shifts) may_freeze[s.var] = 0;
  candidate_index_.assign(num_vars, not_candidate);
  for (std::uint32_t v = 0; v < num_vars; ++v)
    if (candidate[v] != 0) {
      candidate_index_[v] = static_cast<std::uint32_t>(candidates_.size());
      candidates_.push_back(v);
    }
  if (candidates_.empty() && std::find(may_freeze.begin(), may_freeze.end(), 1) == may_freeze.end()) return;

  // Relaxed steps and what they reach; inequalities are taken as satisfiable.
  auto atom = [&](std::uint32_t var, std::uint32_t value) { return task.atom_offset[var] + value; };
  std::vector<std::vector<std::uint32_t>> users(task.num_atoms);
  auto add_unit = [&](std::uint32_t op, bool whole, std::vector<std::uint32_t> atoms_needed,
                      const std::vector<std::uint32_t>& reached) {
    std::sort(atoms_needed.begin(), atoms_needed.end());
    atoms_needed.erase(std::unique(atoms_needed.begin(), atoms_needed.end()), atoms_needed.end());
    Unit unit;
    unit.op = op;
    unit.whole_operator = whole;
    unit.outputs_begin = static_cast<std::uint32_t>(outputs_.size());
    outputs_.insert(outputs_.end(), reached.begin(), reached.end());
    unit.outputs_end = static_cast<std::uint32_t>(outputs_.size());
    for (const std::uint32_t a : atoms_needed) users[a].push_back(static_cast<std::uint32_t>(units_.size()));
    unit_atoms_.insert(unit_atoms_.end(), atoms_needed.begin(), atoms_needed.end());
    unit_atoms_begin_.push_back(static_cast<std::uint32_t>(unit_atoms_.size()));
    initial_missing_.push_back(static_cast<std::uint32_t>(atoms_needed.size()));
    if (atoms_needed.empty()) unconditional_units_.push_back(static_cast<std::uint32_t>(units_.size()));
    units_.push_back(unit);
  };
  unit_atoms_begin_.push_back(0);
  std::vector<std::vector<std::uint32_t>> readers(num_vars);  // per variable that may freeze: units reading it
  auto note_readers = [&](std::span<const Condition> conditions) {
    for (const Condition& c : conditions)
      if (may_freeze[c.var] != 0 && (readers[c.var].empty() || readers[c.var].back() != units_.size()))
        readers[c.var].push_back(static_cast<std::uint32_t>(units_.size()));
  };
  std::vector<std::vector<std::uint32_t>> readers_of(candidates_.size());  // per candidate: the operators reading it
  for (std::uint32_t op = 0; op < task.operators.size(); ++op) {
    const CompiledOperator& o = task.operators[op];
    std::vector<std::uint32_t> pre, reached, read;
    auto note_read = [&](std::uint32_t var) {
      if (candidate_index_[var] != not_candidate) read.push_back(candidate_index_[var]);
    };
    for (const Condition& c : task.span(o.precondition)) {
      note_read(c.var);
      if (c.equal) pre.push_back(atom(c.var, c.value));
    }
    auto reach_assignments = [&](Range add, Range del, std::vector<std::uint32_t>& into) {
      for (const Assignment& a : task.atom_span(add)) into.push_back(atom(a.var, a.value));
      for (const Assignment& a : task.atom_span(del))
        if (task.none_value[a.var] < task.domain_size[a.var]) into.push_back(atom(a.var, task.none_value[a.var]));
    };
    reach_assignments(o.add, o.del, reached);
    for (std::uint32_t s = o.shifts.begin; s < o.shifts.end; ++s)  // any value the table can give
      for (std::uint32_t x = 0; x < task.domain_size[task.shifts[s].var]; ++x)
        reached.push_back(atom(task.shifts[s].var, task.shift_table[task.shifts[s].table + x]));
    for (std::uint32_t e = o.effects.begin; e < o.effects.end; ++e)
      for (const Condition& c : task.span(task.effects[e].condition)) note_read(c.var);
    std::sort(read.begin(), read.end());
    read.erase(std::unique(read.begin(), read.end()), read.end());
    for (const std::uint32_t candidate : read) readers_of[candidate].push_back(op);
    if (!o.satisfiable) continue;
    note_readers(task.span(o.precondition));
    add_unit(op, true, pre, reached);
    for (std::uint32_t e = o.effects.begin; e < o.effects.end; ++e) {
      const CompiledEffect& effect = task.effects[e];
      std::vector<std::uint32_t> needs = pre, effect_reached;
      for (const Condition& c : task.span(effect.condition))
        if (c.equal) needs.push_back(atom(c.var, c.value));
      reach_assignments(effect.add, effect.del, effect_reached);
      // An effect that changes nothing reads nothing that matters; one that does fires as a unit of its own.
      if (effect_reached.empty()) continue;
      note_readers(task.span(effect.condition));
      add_unit(op, false, needs, effect_reached);
    }
  }
  readers_begin_.push_back(0);
  for (std::uint32_t v = 0; v < num_vars; ++v) {
    if (may_freeze[v] == 0) continue;
    frozen_.push_back(v);
    readers_.insert(readers_.end(), readers[v].begin(), readers[v].end());
    readers_begin_.push_back(static_cast<std::uint32_t>(readers_.size()));
  }
  atom_var_.resize(task.num_atoms);
  for (std::uint32_t v = 0; v < num_vars; ++v)
    for (std::uint32_t x = 0; x < task.domain_size[v]; ++x) atom_var_[task.atom_offset[v] + x] = v;
  candidate_readers_begin_.push_back(0);
  for (const std::vector<std::uint32_t>& ops : readers_of) {
    candidate_readers_.insert(candidate_readers_.end(), ops.begin(), ops.end());
    candidate_readers_begin_.push_back(static_cast<std::uint32_t>(candidate_readers_.size()));
  }
  users_begin_.push_back(0);
  for (const std::vector<std::uint32_t>& u : users) {
    users_.insert(users_.end(), u.begin(), u.end());
    users_begin_.push_back(static_cast<std::uint32_t>(users_.size()));
  }
}

void IdleVariables::set_interchangeable(const std::vector<std::string>& objects,
                                        const std::vector<std::vector<std::uint32_t>>& operators_naming) {
  if (objects.empty()) return;
  if (!candidates_.empty()) junk_.emplace(task_, objects, operators_naming);
  const std::set<std::string> named(objects.begin(), objects.end());
  std::vector<std::uint32_t> kept_vars, kept_begin{0}, kept_readers;
  for (std::uint32_t i = 0; i < frozen_.size(); ++i) {
    bool names_one = false;
    for (const task::FactId f : task_.task.variable(frozen_[i]).facts)
      for (const std::string& argument : task_.task.atom(f).arguments)
        names_one = names_one || named.count(argument) != 0;
    if (names_one) continue;
    kept_vars.push_back(frozen_[i]);
    kept_readers.insert(kept_readers.end(), readers_.begin() + readers_begin_[i],
                        readers_.begin() + readers_begin_[i + 1]);
    kept_begin.push_back(static_cast<std::uint32_t>(kept_readers.size()));
  }
  frozen_ = std::move(kept_vars);
  readers_begin_ = std::move(kept_begin);
  readers_ = std::move(kept_readers);
}

bool IdleVariables::clear_idle(Word* state, Workspace& workspace, const Word* parent, Clearing clearing) const {
  if (empty() || clearing == Clearing::off) return false;
  bool any = false;  // nothing to clear when every candidate is "none" already, every frozen one first
  for (const std::uint32_t v : candidates_) any = any || task_.layout.get(state, v) != task_.none_value[v];
  for (const std::uint32_t v : frozen_) any = any || task_.layout.get(state, v) != 0;
  if (!any) return false;
  const Word* basis = parent != nullptr ? parent : state;
  const std::uint32_t words = task_.layout.words();
  if (workspace.basis.size() != words || workspace.basis_clearing != clearing ||
      !std::equal(basis, basis + words, workspace.basis.begin())) {
    workspace.basis.assign(basis, basis + words);
    workspace.basis_clearing = clearing;
    compute_reads(basis, workspace, clearing);
  }
  for (std::uint32_t i = 0; i < candidates_.size(); ++i)
    if (workspace.read[i] == 0) task_.layout.set(state, candidates_[i], task_.none_value[candidates_[i]]);
  for (std::uint32_t i = 0; i < frozen_.size(); ++i)
    if (workspace.frozen[i] != 0) task_.layout.set(state, frozen_[i], 0);
  return workspace.dead_end;
}

void IdleVariables::compute_reads(const Word* state, Workspace& workspace, Clearing clearing) const {
  workspace.missing.assign(initial_missing_.begin(), initial_missing_.end());
  workspace.reached.assign(task_.num_atoms, 0);
  workspace.read.assign(candidates_.size(), 0);
  workspace.live_ops.clear();
  std::vector<std::uint32_t>& queue = workspace.queue;
  queue.clear();
  auto reach = [&](std::uint32_t a) {
    if (workspace.reached[a] == 0) {
      workspace.reached[a] = 1;
      queue.push_back(a);
    }
  };
  auto fire = [&](std::uint32_t u) {
    const Unit& unit = units_[u];
    for (std::uint32_t k = unit.outputs_begin; k < unit.outputs_end; ++k) reach(outputs_[k]);
    if (unit.whole_operator) workspace.live_ops.push_back(unit.op);
  };
  for (const std::uint32_t u : unconditional_units_) fire(u);
  const auto num_vars = static_cast<std::uint32_t>(task_.domain_size.size());
  for (std::uint32_t v = 0; v < num_vars; ++v) reach(task_.atom_offset[v] + task_.layout.get(state, v));
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::uint32_t a = queue[head];
    for (std::uint32_t k = users_begin_[a]; k < users_begin_[a + 1]; ++k)
      if (--workspace.missing[users_[k]] == 0) fire(users_[k]);
  }
  workspace.live.resize(task_.operators.size(), 0);
  workspace.is_pruned.resize(task_.operators.size(), 0);
  for (const std::uint32_t op : workspace.live_ops) workspace.live[op] = 1;
  workspace.pruned.clear();
  if (clearing == Clearing::idle_and_junk && watches_junk())
    junk_->prune(workspace.live, workspace.pruned, workspace.is_pruned);
  // A candidate is read when one of its readers can apply and is not pruned (usually one of the first).
  for (std::uint32_t i = 0; i < candidates_.size(); ++i)
    for (std::uint32_t k = candidate_readers_begin_[i]; k < candidate_readers_begin_[i + 1]; ++k) {
      const std::uint32_t op = candidate_readers_[k];
      if (workspace.live[op] != 0 && workspace.is_pruned[op] == 0) {
        workspace.read[i] = 1;
        break;
      }
    }
  for (const std::uint32_t op : workspace.live_ops) workspace.live[op] = 0;
  for (const std::uint32_t op : workspace.pruned) workspace.is_pruned[op] = 0;
  workspace.dead_end = false;
  for (const Condition& c : task_.goal)
    if (c.equal && workspace.reached[task_.atom_offset[c.var] + c.value] == 0) workspace.dead_end = true;
  // Frozen: no reader has all its atoms on other variables reached (pruning aside: it does not change what
  // the search can apply).
  workspace.frozen.assign(frozen_.size(), 1);
  for (std::uint32_t i = 0; i < frozen_.size(); ++i)
    for (std::uint32_t r = readers_begin_[i]; r < readers_begin_[i + 1] && workspace.frozen[i] != 0; ++r) {
      const std::uint32_t u = readers_[r];
      if (workspace.missing[u] == 0) {  // it fired
        workspace.frozen[i] = 0;
        break;
      }
      bool all_reached = true;
      for (std::uint32_t k = unit_atoms_begin_[u]; k < unit_atoms_begin_[u + 1] && all_reached; ++k)
        all_reached = atom_var_[unit_atoms_[k]] == frozen_[i] || workspace.reached[unit_atoms_[k]] != 0;
      if (all_reached) workspace.frozen[i] = 0;
    }
}

}  // namespace artiplan::search::detail
