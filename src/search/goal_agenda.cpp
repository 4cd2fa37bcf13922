#include "search/goal_agenda.hpp"

#include <algorithm>
#include <functional>

namespace artiplan::search::detail {

namespace {

/// Whether applying `op` in a state where var = value holds (and op is applicable) necessarily makes it false.
bool destroys(const CompiledTask& t, const CompiledOperator& op, Assignment a) {
  for (const Condition& c : t.span(op.precondition))
    if (c.var == a.var && c.equal != (c.value == a.value)) return true;  // not applicable while a holds
  for (const Assignment& d : t.atom_span(op.del))
    if (d.var == a.var && d.value == a.value) {
      bool re_added = false;
      for (const Assignment& x : t.atom_span(op.add)) re_added = re_added || (x.var == a.var && x.value == a.value);
      if (!re_added) return true;
    }
  for (const Assignment& x : t.atom_span(op.add))
    if (x.var == a.var && x.value != a.value) return true;
  for (std::uint32_t s = op.shifts.begin; s < op.shifts.end; ++s)
    if (t.shifts[s].var == a.var && t.shift_table[t.shifts[s].table + a.value] != a.value) return true;
  for (std::uint32_t e = op.effects.begin; e < op.effects.end; ++e) {
    const CompiledEffect& effect = t.effects[e];
    bool hits = false;
    for (const Assignment& x : t.atom_span(effect.add)) hits = hits || (x.var == a.var && x.value != a.value);
    for (const Assignment& d : t.atom_span(effect.del)) hits = hits || (d.var == a.var && d.value == a.value);
    if (!hits) continue;
    // It must fire whenever a holds and op is applicable: each condition is a itself or in the precondition.
    bool fires = true;
    for (const Condition& c : t.span(effect.condition)) {
      bool implied = c.var == a.var && c.equal == (c.value == a.value);
      for (const Condition& p : t.span(op.precondition))
        implied = implied || (p.var == c.var && p.equal == c.equal && p.value == c.value) ||
                  (p.equal && p.var == c.var && !c.equal && p.value != c.value);
      fires = fires && implied;
    }
    if (fires) return true;
  }
  return false;
}

bool achieves(const CompiledTask& t, const CompiledOperator& op, Assignment b) {
  for (const Assignment& x : t.atom_span(op.add))
    if (x.var == b.var && x.value == b.value) return true;
  for (std::uint32_t s = op.shifts.begin; s < op.shifts.end; ++s) {
    if (t.shifts[s].var != b.var) continue;
    for (std::uint32_t v = 0; v < t.domain_size[b.var]; ++v)
      if (v != b.value && t.shift_table[t.shifts[s].table + v] == b.value) return true;
  }
  for (std::uint32_t e = op.effects.begin; e < op.effects.end; ++e)
    for (const Assignment& x : t.atom_span(t.effects[e].add))
      if (x.var == b.var && x.value == b.value) return true;
  return false;
}

}  // namespace

std::vector<std::vector<Condition>> goal_agenda(const CompiledTask& t, std::uint64_t work_budget) {
  std::vector<Assignment> goals;
  std::vector<Condition> others;  // inequalities: kept for the last stage
  for (const Condition& c : t.goal) {
    if (c.equal) goals.push_back({c.var, c.value});
    else others.push_back(c);
  }
  const std::size_t n = goals.size();
  std::vector<std::vector<Condition>> single{t.goal};
  if (n < 2) return single;

  // Achievers of each goal.
  std::vector<std::vector<std::uint32_t>> achievers(n);
  std::uint64_t work = 0;
  for (std::uint32_t o = 0; o < t.operators.size(); ++o) {
    const CompiledOperator& op = t.operators[o];
    if (!op.satisfiable) continue;
    for (std::size_t g = 0; g < n; ++g)
      if (achieves(t, op, goals[g])) achievers[g].push_back(o);
    work += n;
    if (work > work_budget) return single;
  }
  // before[b] lists the goals a that b must precede.
  std::vector<std::vector<std::uint32_t>> before(n);
  for (std::size_t b = 0; b < n; ++b) {
    if (achievers[b].empty()) continue;
    for (std::size_t a = 0; a < n; ++a) {
      if (a == b || goals[a].var == goals[b].var) continue;
      bool all = true;
      for (std::uint32_t o : achievers[b]) {
        ++work;
        if (!destroys(t, t.operators[o], goals[a])) {
          all = false;
          break;
        }
      }
      if (work > work_budget) return single;
      if (all) before[b].push_back(static_cast<std::uint32_t>(a));
    }
  }

  // Strongly connected components (Tarjan, iterative over goal ids in order: deterministic).
  std::vector<int> index(n, -1), low(n, 0), component(n, -1);
  std::vector<bool> on_stack(n, false);
  std::vector<std::uint32_t> stack;
  int counter = 0, components = 0;
  std::function<void(std::uint32_t)> connect = [&](std::uint32_t v) {
    index[v] = low[v] = counter++;
    stack.push_back(v);
    on_stack[v] = true;
    for (std::uint32_t w : before[v]) {
      if (index[w] < 0) {
        connect(w);
        low[v] = std::min(low[v], low[w]);
      } else if (on_stack[w]) {
        low[v] = std::min(low[v], index[w]);
      }
    }
    if (low[v] == index[v]) {
      std::uint32_t w = 0;
      do {
        w = stack.back();
        stack.pop_back();
        on_stack[w] = false;
        component[w] = components;
      } while (w != v);
      ++components;
    }
  };
  for (std::uint32_t v = 0; v < n; ++v)
    if (index[v] < 0) connect(v);
  // Tarjan numbers components in reverse topological order of `before`: a component's successors come first.
  // Level of a component = 1 + the highest level of the components that must precede it.
  std::vector<int> level(components, 0);
  for (int c = components - 1; c >= 0; --c)
    for (std::uint32_t v = 0; v < n; ++v) {
      if (component[v] != c) continue;
      for (std::uint32_t w : before[v])
        if (component[w] != c) level[component[w]] = std::max(level[component[w]], level[c] + 1);
    }
  const int levels = *std::max_element(level.begin(), level.end()) + 1;
  if (levels == 1) return single;
  std::vector<std::vector<Condition>> stages(levels);
  for (std::uint32_t v = 0; v < n; ++v) stages[level[component[v]]].push_back({goals[v].var, goals[v].value, true});
  stages.back().insert(stages.back().end(), others.begin(), others.end());
  return stages;
}

}  // namespace artiplan::search::detail
