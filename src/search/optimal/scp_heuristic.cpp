#include "search/optimal/scp_heuristic.hpp"

#include <algorithm>
#include <chrono>
#include <sstream>

#include "search/optimal/projection.hpp"

namespace artiplan::search::optimal {

std::string ScpSummary::describe() const {
  std::ostringstream s;
  s << patterns << " pattern databases (" << informative_patterns << " informative, " << abstract_states
    << " abstract states, " << transitions << " transitions), saturated cost partitioning over " << orders
    << " orders, built in " << build_seconds << " s"
    << (complete ? "" : " (pattern collection cut short by its budget)");
  return s.str();
}

ScpHeuristic::ScpHeuristic(const detail::CompiledTask& task, bool unit_costs, ScpOptions options)
    : task_(task), unit_costs_(unit_costs), options_(options) {}

ScpHeuristic::ScpHeuristic(const task::Task& task, bool unit_costs, ScpOptions options)
    : owned_(std::make_unique<detail::CompiledTask>(task)),
      task_(*owned_),
      unit_costs_(unit_costs),
      options_(options) {}

bool ScpHeuristic::build() {
  if (built_) return true;
  const auto start = std::chrono::steady_clock::now();
  auto stopped = [this] { return interrupt_.stop && interrupt_.stop(); };
  summary_ = {};

  const CausalGraph graph(task_, stopped);
  if (!graph.complete()) return false;
  const std::vector<std::vector<std::uint32_t>> patterns = select_patterns(task_, graph, options_.patterns);
  const EffectIndex index(task_);
  std::vector<Projection> projections;
  projections.reserve(patterns.size());
  for (const std::vector<std::uint32_t>& pattern : patterns) {
    if (stopped()) return false;
    projections.emplace_back(task_, index, pattern);
    summary_.transitions += projections.back().num_transitions();
    summary_.abstract_states += projections.back().num_states();
    if (summary_.transitions > options_.max_transitions && projections.size() > 1) {
      summary_.transitions -= projections.back().num_transitions();
      summary_.abstract_states -= projections.back().num_states();
      projections.pop_back();
      summary_.complete = false;
      break;
    }
  }
  if (projections.size() < patterns.size()) summary_.complete = false;
  summary_.patterns = projections.size();

  lookups_.clear();
  std::size_t offset = 0;
  for (const Projection& p : projections) {
    Lookup lookup;
    lookup.vars = p.pattern();
    std::uint32_t m = 1;
    for (std::uint32_t v : lookup.vars) {
      lookup.multipliers.push_back(m);
      m *= task_.domain_size[v];
    }
    lookup.offset = offset;
    offset += p.num_states();
    lookups_.push_back(std::move(lookup));
  }

  std::vector<std::int64_t> costs(task_.operators.size(), 1);
  if (!unit_costs_)
    for (std::size_t o = 0; o < costs.size(); ++o) costs[o] = std::max<std::int64_t>(0, task_.operators[o].cost);

  // Causal-graph sources first, and the reverse (sinks first): a chain that moves from either end is covered.
  std::vector<std::uint32_t> reversed_rank(graph.rank().size());
  for (std::size_t v = 0; v < reversed_rank.size(); ++v)
    reversed_rank[v] = static_cast<std::uint32_t>(reversed_rank.size() - 1 - graph.rank()[v]);
  std::vector<std::vector<std::size_t>> orders = {order_by_rank(patterns, graph.rank()),
                                                  order_by_rank(patterns, reversed_rank)};
  tables_.clear();
  for (const std::vector<std::size_t>& order : orders) {
    std::vector<std::int64_t> table(offset, 0);
    std::vector<std::int64_t> remaining = costs;
    for (std::size_t i : order) {
      if (i >= projections.size()) continue;  // cut by the budget
      if (stopped()) return false;
      const std::vector<std::int64_t> h = projections[i].distances(remaining);
      projections[i].subtract_saturated_costs(h, remaining);
      std::copy(h.begin(), h.end(), table.begin() + static_cast<std::ptrdiff_t>(lookups_[i].offset));
    }
    tables_.push_back(std::move(table));
  }
  // A projection whose distances are 0 in every order adds nothing: drop it from the evaluation.
  std::vector<Lookup> kept;
  std::vector<std::vector<std::int64_t>> compact(tables_.size());
  for (std::size_t i = 0; i < lookups_.size(); ++i) {
    const std::size_t begin = lookups_[i].offset, end = begin + projections[i].num_states();
    bool informative = false;
    for (const auto& table : tables_)
      informative = informative || std::any_of(table.begin() + static_cast<std::ptrdiff_t>(begin),
                                               table.begin() + static_cast<std::ptrdiff_t>(end),
                                               [](std::int64_t h) { return h != 0; });
    if (!informative) continue;
    Lookup lookup = std::move(lookups_[i]);
    lookup.offset = compact.empty() ? 0 : compact[0].size();
    for (std::size_t t = 0; t < tables_.size(); ++t)
      compact[t].insert(compact[t].end(), tables_[t].begin() + static_cast<std::ptrdiff_t>(begin),
                        tables_[t].begin() + static_cast<std::ptrdiff_t>(end));
    kept.push_back(std::move(lookup));
  }
  lookups_ = std::move(kept);
  tables_ = std::move(compact);
  summary_.informative_patterns = lookups_.size();
  summary_.orders = tables_.size();
  summary_.build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  built_ = true;
  return true;
}

std::int64_t ScpHeuristic::evaluate_values(const std::vector<std::uint32_t>& values) const {
  std::int64_t best = 0;
  for (const std::vector<std::int64_t>& table : tables_) {
    std::int64_t sum = 0;
    for (const Lookup& lookup : lookups_) {
      std::size_t index = lookup.offset;
      for (std::size_t i = 0; i < lookup.vars.size(); ++i) index += values[lookup.vars[i]] * lookup.multipliers[i];
      const std::int64_t h = table[index];
      if (h == Projection::infinity) return dead_end;  // no goal state reachable even in the abstraction
      sum += h;
    }
    best = std::max(best, sum);
  }
  return best;
}

std::int64_t ScpHeuristic::evaluate(std::span<const task::FactId> true_facts) {
  interrupt_.reset();
  if (!build()) {
    interrupt_.fired = true;
    return 0;
  }
  const std::size_t n = task_.domain_size.size();
  values_.resize(n);
  for (std::size_t v = 0; v < n; ++v)
    values_[v] = task_.none_value[v] < task_.domain_size[v] ? task_.none_value[v] : 0U;
  for (task::FactId f : true_facts) {
    const task::FactInfo& info = task_.task.fact(f);
    values_[info.variable] = info.value;
  }
  return evaluate_values(values_);
}

std::size_t ScpHeuristic::memory_bytes() const {
  std::size_t bytes = sizeof(*this) + values_.size() * sizeof(std::uint32_t);
  for (const auto& table : tables_) bytes += table.size() * sizeof(std::int64_t);
  for (const Lookup& l : lookups_) bytes += sizeof(Lookup) + 2 * l.vars.size() * sizeof(std::uint32_t);
  return bytes;
}

}  // namespace artiplan::search::optimal
