#include "search/lama.hpp"

#include <algorithm>
#include <cmath>

namespace artiplan::search::detail {

LamaSearch::LamaSearch(const CompiledTask& task, const SuccessorGenerator& generator, const SearchOptions& options,
                       LimitGuard& guard, Heuristic& ff, landmarks::LandmarkCount* landmarks, LamaConfig config)
    : SearchBase(task, generator, options, guard),
      ff_(ff),
      lm_(landmarks),
      config_(config),
      lm_words_(landmarks != nullptr ? landmarks->words() : 0),
      num_queues_(landmarks != nullptr ? 4 : 2),
      scratch_accepted_(lm_words_),
      preferred_mask_(task.operators.size(), 0) {}

std::size_t LamaSearch::memory_bytes() const {
  std::size_t entries = 0;
  for (const Queue& q : queues_) entries += q.size();
  return base_memory_bytes() + entries * sizeof(Entry) * 2 + ops_.capacity() * 4 + accepted_.capacity() * 8 +
         closed_.capacity() + typed_.memory_bytes();
}

std::int64_t LamaSearch::key(std::int64_t g, std::int64_t h) const {
  if (config_.weight == 0) return h;
  return g + static_cast<std::int64_t>(std::llround(config_.weight * static_cast<double>(h)));
}

void LamaSearch::grow_accepted() {
  const std::size_t needed = static_cast<std::size_t>(registry_.size()) * lm_words_;
  if (accepted_.size() < needed) accepted_.resize(std::max(needed, accepted_.size() * 2), 0);
}

bool LamaSearch::pop(StateId& parent, std::uint32_t& op) {
  // The non-empty list with the lowest priority; each pop costs its list one unit (Fast Downward's alternation).
  std::size_t best = num_queues_;
  for (std::size_t q = 0; q < num_queues_; ++q)
    if (!queues_[q].empty() && (best == num_queues_ || priority_[q] < priority_[best])) best = q;
  if (!typed_.empty() && (best == num_queues_ || priority_[4] < priority_[best])) {
    ++priority_[4];
    const Successor next = typed_.pop();
    parent = next.parent;
    op = next.op;
    return true;
  }
  if (best == num_queues_) return false;
  ++priority_[best];
  Entry entry = queues_[best].top();
  queues_[best].pop();
  parent = entry.parent;
  op = ops_[entry.begin++];
  if (entry.begin < entry.end) queues_[best].push(entry);
  return true;
}

bool LamaSearch::evaluate(StateId state) {
  ++stats_.evaluated;
  const Word* s = registry_.get(state);
  collect_true_facts(s);
  h_ff_ = ff_.evaluate(true_facts_);
  if (ff_.interrupted() || h_ff_ == Heuristic::dead_end) return false;
  if (lm_ != nullptr) {
    h_lm_ = lm_->evaluate(s, accepted(state));
    if (h_lm_ == Heuristic::dead_end) return false;
  }
  return true;
}

void LamaSearch::expand(StateId state) {
  ++stats_.expanded;
  bool progress = false;
  if (h_ff_ < best_ff_) {
    progress = best_ff_ != std::numeric_limits<std::int64_t>::max();
    best_ff_ = h_ff_;
  }
  if (lm_ != nullptr && h_lm_ < best_lm_) {
    progress = progress || best_lm_ != std::numeric_limits<std::int64_t>::max();
    best_lm_ = h_lm_;
  }
  if (progress && config_.preferred_operators)
    for (std::size_t q = 1; q < num_queues_; q += 2) priority_[q] -= config_.boost;
  const Word* s = registry_.get(state);
  generator_.applicable(s, applicable_);
  preferred_.clear();
  if (config_.preferred_operators) {
    for (std::uint32_t op : ff_.preferred_operators()) preferred_.push_back(op);
    if (lm_ != nullptr && config_.landmark_preferred) {
      lm_->preferred(s, applicable_, lm_preferred_);
      preferred_.insert(preferred_.end(), lm_preferred_.begin(), lm_preferred_.end());
    }
    for (std::uint32_t op : preferred_) preferred_mask_[op] = 1;
  }
  // Keys use the parent's values (lazy search) and the successors' g, which differ only with costs under
  // weighted A*: with costs, one entry per distinct operator cost keeps the keys exact.
  const std::int64_t g = g_[state];
  auto push_group = [&](bool only_preferred) {
    const auto begin = static_cast<std::uint32_t>(ops_.size());
    for (std::uint32_t op : applicable_)
      if (!only_preferred || preferred_mask_[op] != 0) ops_.push_back(op);
    const auto end = static_cast<std::uint32_t>(ops_.size());
    if (begin == end) return;
    const std::uint64_t seq = sequence_++;
    const std::size_t first = only_preferred ? 1 : 0;
    if (config_.weight == 0 || unit_cost_) {
      const std::int64_t next_g = g + (applicable_.empty() ? 0 : op_cost(ops_[begin]));
      queues_[first].push({key(next_g, h_ff_), seq, state, begin, end});
      if (lm_ != nullptr) queues_[first + 2].push({key(next_g, h_lm_), seq, state, begin, end});
      return;
    }
    // Weighted A* with costs: sort the group by cost and push one entry per cost.
    std::stable_sort(ops_.begin() + begin, ops_.begin() + end,
                     [&](std::uint32_t a, std::uint32_t b) { return op_cost(a) < op_cost(b); });
    for (std::uint32_t i = begin; i < end;) {
      std::uint32_t j = i + 1;
      while (j < end && op_cost(ops_[j]) == op_cost(ops_[i])) ++j;
      const std::int64_t next_g = g + op_cost(ops_[i]);
      queues_[first].push({key(next_g, h_ff_), seq, state, i, j});
      if (lm_ != nullptr) queues_[first + 2].push({key(next_g, h_lm_), seq, state, i, j});
      i = j;
    }
  };
  push_group(false);
  if (!preferred_.empty()) push_group(true);
  if (config_.type_based)
    for (std::uint32_t op : applicable_) typed_.push(h_ff_, g + op_cost(op), {state, op});
  for (std::uint32_t op : preferred_) preferred_mask_[op] = 0;
}

Outcome LamaSearch::run() {
  Outcome outcome;
  transition_.initial_state(scratch_.data());
  const StateId root = add_root(scratch_.data());
  if (root == no_state) {
    outcome.message = "the pruner rejects the initial state";
    return outcome;
  }
  grow_accepted();
  if (lm_ != nullptr) lm_->initial(registry_.get(root), accepted(root));
  closed_.assign(1, 1);
  if (task_.is_goal(registry_.get(root))) {
    outcome.status = Status::solved;
    return outcome;
  }
  if (!evaluate(root)) {
    if (guard_.expired()) {
      outcome.status = Status::time_limit;
      return outcome;
    }
    outcome.message = "the initial state is a dead end: no plan exists";
    return outcome;
  }
  expand(root);
  while (true) {
    if (auto limit = guard_.check([this] { return memory_bytes(); })) {
      outcome.status = *limit;
      return outcome;
    }
    StateId parent = no_state;
    std::uint32_t op = 0;
    if (!pop(parent, op)) break;
    const std::int64_t g = g_[parent] + op_cost(op);
    if (g >= config_.cost_bound) {
      ++bound_pruned_;
      continue;
    }
    bool is_new = false;
    const StateId state = generate(parent, op, is_new);
    if (state == no_state) continue;
    if (is_new) {
      grow_accepted();
      if (lm_ != nullptr) lm_->progress(accepted(parent), registry_.get(state), accepted(state));
    } else {
      // Another path: a landmark counts as accepted only if it is on every path found so far.
      if (lm_ != nullptr) {
        lm_->progress(accepted(parent), registry_.get(state), scratch_accepted_.data());
        std::uint64_t* mine = accepted(state);
        for (std::uint32_t w = 0; w < lm_words_; ++w) mine[w] &= scratch_accepted_[w];
      }
      if (!config_.reopen || g >= g_[state]) continue;
    }
    set_node(state, parent, op, g);
    if (closed_.size() < registry_.size()) closed_.resize(registry_.size(), 0);
    closed_[state] = 1;
    if (task_.is_goal(registry_.get(state))) {
      outcome.status = Status::solved;
      outcome.plan = extract_plan(state);
      outcome.cost = plan_cost(outcome.plan);
      return outcome;
    }
    if (!evaluate(state)) {
      if (guard_.expired()) {
        outcome.status = Status::time_limit;
        return outcome;
      }
      continue;
    }
    expand(state);
  }
  outcome.status = Status::unsolvable;
  if (bound_pruned_ > 0) {
    outcome.complete = false;
    outcome.message = "no plan cheaper than the bound";
  } else {
    outcome.message = "the search space is exhausted: no plan exists";
  }
  return outcome;
}

}  // namespace artiplan::search::detail
