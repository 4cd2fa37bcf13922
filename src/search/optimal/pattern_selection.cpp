#include "search/optimal/pattern_selection.hpp"

#include <algorithm>
#include <numeric>
#include <tuple>

namespace artiplan::search::optimal {

using detail::CompiledTask;
using detail::Condition;

namespace {

constexpr std::size_t max_dense_variables = 4096;

/// Tarjan's strongly connected components, iteratively; returns the component of every vertex, numbered so
/// that every arc goes from a component to one with an equal or higher number (sources first).
std::vector<std::uint32_t> components_in_topological_order(const std::vector<std::vector<std::uint32_t>>& succ) {
  const std::size_t n = succ.size();
  constexpr std::uint32_t unvisited = ~0U;
  std::vector<std::uint32_t> index(n, unvisited), low(n, 0), component(n, unvisited);
  std::vector<std::uint32_t> stack;
  std::vector<bool> on_stack(n, false);
  std::uint32_t next_index = 0, num_components = 0;
  std::vector<std::pair<std::uint32_t, std::size_t>> call;  // (vertex, next successor position)
  for (std::uint32_t root = 0; root < n; ++root) {
    if (index[root] != unvisited) continue;
    call.emplace_back(root, 0);
    index[root] = low[root] = next_index++;
    stack.push_back(root);
    on_stack[root] = true;
    while (!call.empty()) {
      auto& [v, pos] = call.back();
      if (pos < succ[v].size()) {
        const std::uint32_t w = succ[v][pos++];
        if (index[w] == unvisited) {
          index[w] = low[w] = next_index++;
          stack.push_back(w);
          on_stack[w] = true;
          call.emplace_back(w, 0);
        } else if (on_stack[w]) {
          low[v] = std::min(low[v], index[w]);
        }
        continue;
      }
      const std::uint32_t done = v;
      call.pop_back();
      if (!call.empty()) low[call.back().first] = std::min(low[call.back().first], low[done]);
      if (low[done] == index[done]) {
        std::uint32_t w;
        do {
          w = stack.back();
          stack.pop_back();
          on_stack[w] = false;
          component[w] = num_components;
        } while (w != done);
        ++num_components;
      }
    }
  }
  // Tarjan numbers components sinks first; reverse for sources first.
  for (std::uint32_t& c : component) c = num_components - 1 - c;
  return component;
}

}  // namespace

CausalGraph::CausalGraph(const CompiledTask& task, const std::function<bool()>& stop)
    : n_(task.domain_size.size()), dense_(n_ <= max_dense_variables) {
  if (dense_) adjacent_.assign(n_ * n_, false);
  std::vector<std::vector<std::uint32_t>> reads_to_writes(n_);
  std::vector<std::uint32_t> pre, writes, cond, effect_writes;
  auto connect = [&](std::uint32_t u, std::uint32_t v) {
    if (u == v) return;
    if (dense_) adjacent_[u * n_ + v] = adjacent_[v * n_ + u] = true;
  };
  auto unique = [](std::vector<std::uint32_t>& list) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  };
  for (std::uint32_t o = 0; o < task.operators.size(); ++o) {
    if ((o & 255U) == 0 && stop && stop()) {
      complete_ = false;
      break;
    }
    const detail::CompiledOperator& op = task.operators[o];
    if (!op.satisfiable) continue;
    pre.clear();
    writes.clear();
    for (const Condition& c : task.span(op.precondition)) pre.push_back(c.var);
    for (const detail::Assignment& a : task.atom_span(op.del)) writes.push_back(a.var);
    for (const detail::Assignment& a : task.atom_span(op.add)) writes.push_back(a.var);
    for (std::uint32_t s = op.shifts.begin; s < op.shifts.end; ++s) writes.push_back(task.shifts[s].var);
    for (std::uint32_t e = op.effects.begin; e < op.effects.end; ++e) {
      cond.clear();
      effect_writes.clear();
      for (const Condition& c : task.span(task.effects[e].condition)) cond.push_back(c.var);
      for (const detail::Assignment& a : task.atom_span(task.effects[e].del)) effect_writes.push_back(a.var);
      for (const detail::Assignment& a : task.atom_span(task.effects[e].add)) effect_writes.push_back(a.var);
      unique(cond);
      unique(effect_writes);
      for (std::uint32_t u : cond)
        for (std::uint32_t v : effect_writes)
          if (u != v) {
            reads_to_writes[u].push_back(v);
            connect(u, v);
          }
      writes.insert(writes.end(), effect_writes.begin(), effect_writes.end());
    }
    unique(pre);
    unique(writes);
    for (std::uint32_t u : pre)
      for (std::uint32_t v : writes)
        if (u != v) {
          reads_to_writes[u].push_back(v);
          connect(u, v);
        }
    if (dense_)
      for (std::size_t i = 0; i < writes.size(); ++i)
        for (std::size_t j = i + 1; j < writes.size(); ++j) connect(writes[i], writes[j]);
  }
  for (auto& list : reads_to_writes) unique(list);
  const std::vector<std::uint32_t> component = components_in_topological_order(reads_to_writes);
  std::vector<std::uint32_t> by_rank(n_);
  std::iota(by_rank.begin(), by_rank.end(), 0U);
  std::stable_sort(by_rank.begin(), by_rank.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return component[a] < component[b]; });
  rank_.resize(n_);
  for (std::uint32_t r = 0; r < n_; ++r) rank_[by_rank[r]] = r;
}

std::vector<std::vector<std::uint32_t>> select_patterns(const CompiledTask& task, const CausalGraph& graph,
                                                        const PatternBudget& budget) {
  const std::size_t n = task.domain_size.size();
  std::vector<bool> is_goal(n, false);
  for (const Condition& c : task.goal) is_goal[c.var] = true;
  auto usable = [&](std::uint32_t v) { return !task.task.variable(v).derived; };
  const std::vector<std::uint32_t>& rank = graph.rank();

  std::vector<std::vector<std::uint32_t>> patterns;
  std::size_t total = 0;
  for (std::uint32_t v = 0; v < n; ++v)
    if (is_goal[v] && usable(v) && task.domain_size[v] <= budget.max_pattern_states) {
      patterns.push_back({v});
      total += task.domain_size[v];
    }
  struct Pair {
    std::uint32_t u, v, distance;
  };
  std::vector<Pair> pairs;
  for (std::uint32_t u = 0; u < n; ++u)
    for (std::uint32_t v = u + 1; v < n; ++v) {
      if (!(is_goal[u] || is_goal[v]) || !usable(u) || !usable(v) || !graph.connected(u, v)) continue;
      if (static_cast<std::size_t>(task.domain_size[u]) * task.domain_size[v] > budget.max_pattern_states) continue;
      pairs.push_back({u, v, rank[u] > rank[v] ? rank[u] - rank[v] : rank[v] - rank[u]});
    }
  std::stable_sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.distance < b.distance; });
  for (const Pair& p : pairs) {
    const std::size_t states = static_cast<std::size_t>(task.domain_size[p.u]) * task.domain_size[p.v];
    if (total + states > budget.max_total_states) break;
    patterns.push_back({p.u, p.v});
    total += states;
  }
  return patterns;
}

std::vector<std::size_t> order_by_rank(const std::vector<std::vector<std::uint32_t>>& patterns,
                                       const std::vector<std::uint32_t>& rank) {
  auto key = [&](std::size_t i) {
    std::uint32_t high = 0, low = ~0U;
    for (std::uint32_t v : patterns[i]) {
      high = std::max(high, rank[v]);
      low = std::min(low, rank[v]);
    }
    return std::make_tuple(high, ~low, i);
  };
  std::vector<std::size_t> order(patterns.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
  return order;
}

}  // namespace artiplan::search::optimal
