#include "search/best_first.hpp"

namespace artiplan::search::detail {

BestFirstSearch::BestFirstSearch(const CompiledTask& task, const SuccessorGenerator& generator,
                                 const SearchOptions& options, LimitGuard& guard, NodeEvaluator& evaluator,
                                 BestFirstConfig config)
    : SearchBase(task, generator, options, guard),
      evaluator_(evaluator),
      config_(std::move(config)),
      preferred_mask_(task.operators.size(), false) {
  use_symmetry(config_.symmetry);
}

std::size_t BestFirstSearch::memory_bytes() const {
  return base_memory_bytes() + (open_.size() + preferred_open_.size()) * sizeof(Entry) * 2 + ops_.capacity() * 4 +
         closed_.capacity() + typed_open_.memory_bytes() + evaluator_.memory_bytes();
}

void BestFirstSearch::push(const Entry& entry, bool preferred, std::int64_t g) {
  if (preferred && config_.preferred_operators) preferred_open_.push(entry);
  open_.push(entry);  // preferred successors go into both queues, as in Fast Downward's alternation
  if (config_.type_based) typed_open_.push(entry.key[0], g, {entry.key[0], entry.state, no_operator});
}

void BestFirstSearch::push_successors(StateId state, const Key& key) {
  const std::uint64_t sequence = sequence_++;
  auto push_list = [&](Queue& queue, bool only_preferred) {
    const auto begin = static_cast<std::uint32_t>(ops_.size());
    for (std::uint32_t op : applicable_)
      if (!only_preferred || preferred_mask_[op]) ops_.push_back(op);
    const auto end = static_cast<std::uint32_t>(ops_.size());
    if (begin < end) queue.push({key, sequence, state, begin, end});
  };
  push_list(open_, false);
  if (config_.preferred_operators) push_list(preferred_open_, true);
  if (config_.type_based)
    for (std::uint32_t op : applicable_) typed_open_.push(key[0], g_[state] + op_cost(op), {key[0], state, op});
}

bool BestFirstSearch::pop(Entry& entry, std::uint32_t& op) {
  // Every third pop outside a boost is the type-based list's, or every pop once the others are empty.
  const bool others_empty = open_.empty() && preferred_open_.empty();
  if (!typed_open_.empty() && (others_empty || (preferred_priority_ <= 0 && ++typed_turns_ % 3 == 0))) {
    const TypedEntry typed = typed_open_.pop();
    entry = Entry{{typed.key0, 0, 0}, 0, typed.state, 0, 0};
    op = typed.op;
    return true;
  }
  // Alternate between the queues; after progress the preferred queue gets a run of extra turns.
  bool use_preferred = !preferred_open_.empty() && (preferred_priority_ > 0 || (++turns_ & 1) == 0);
  if (others_empty) return false;
  if (open_.empty()) use_preferred = true;
  Queue& queue = use_preferred ? preferred_open_ : open_;
  if (use_preferred && preferred_priority_ > 0) --preferred_priority_;
  entry = queue.top();
  queue.pop();
  op = no_operator;
  if (entry.begin < entry.end) {
    op = ops_[entry.begin];
    Entry rest = entry;
    if (++rest.begin < rest.end) queue.push(rest);
  }
  return true;
}

Outcome BestFirstSearch::solved(StateId goal) {
  Outcome outcome;
  outcome.status = Status::solved;
  outcome.plan = extract_plan(goal);
  outcome.cost = plan_cost(outcome.plan);
  return outcome;
}

Outcome BestFirstSearch::time_limit() {
  Outcome outcome;
  outcome.status = Status::time_limit;
  return outcome;
}

Outcome BestFirstSearch::exhausted() const {
  Outcome outcome;
  outcome.status = Status::unsolvable;
  if (bound_pruned_ > 0) {
    outcome.complete = false;
    outcome.message = "no plan cheaper than the bound";
  } else {
    outcome.message = "the search space is exhausted: no plan exists";
  }
  return outcome;
}

Outcome BestFirstSearch::run() {
  return config_.lazy ? run_lazy() : run_eager();
}

Outcome BestFirstSearch::run_eager() {
  Outcome outcome;
  transition_.initial_state(scratch_.data());
  const StateId root = add_root(scratch_.data());
  if (root == no_state) {
    outcome.message = "the pruner rejects the initial state";
    return outcome;
  }
  Key key{};
  ++stats_.evaluated;
  const bool root_alive = evaluator_.evaluate(registry_.get(root), nullptr, 0, key);
  if (guard_.expired()) return time_limit();  // the evaluation was interrupted: its value means nothing
  if (!root_alive) {
    outcome.message = "the initial state is a dead end: no plan exists";
    return outcome;
  }
  if (config_.reopen) key[2] = 0;
  push({key, sequence_++, root, 0, 0}, false, 0);
  std::vector<std::uint32_t> preferred_ops;
  while (true) {
    if (auto limit = guard_.check([this] { return memory_bytes(); })) {
      outcome.status = *limit;
      return outcome;
    }
    Entry entry{};
    std::uint32_t unused_op = 0;  // eager entries are states
    if (!pop(entry, unused_op)) return exhausted();
    const StateId state = entry.state;
    closed_.resize(registry_.size(), 0);
    if (closed_[state] != 0) continue;                          // a stale entry (reached again, or already expanded)
    if (config_.reopen && entry.key[2] != g_[state]) continue;  // superseded by a cheaper path
    closed_[state] = 1;
    if (task_.is_goal(registry_.get(state))) return solved(state);
    ++stats_.expanded;
    if (entry.key[0] < best_key0_) {
      if (best_key0_ != std::numeric_limits<std::int64_t>::max()) preferred_priority_ += 1000;
      best_key0_ = entry.key[0];
    }
    // The parent's preferred operators were computed when it was evaluated: recompute them now only if asked.
    preferred_ops.clear();
    if (config_.preferred_operators) {
      Key ignored{};
      evaluator_.evaluate(registry_.get(state), nullptr, g_[state], ignored);
      if (guard_.expired()) return time_limit();
      for (std::uint32_t op : evaluator_.preferred()) preferred_ops.push_back(op);
      for (std::uint32_t op : preferred_ops) preferred_mask_[op] = true;
    }
    collect_applicable(registry_.get(state));
    const std::vector<std::uint32_t> ops = applicable_;  // evaluators may call back into the generator
    for (std::uint32_t op : ops) {
      // Checked per successor too: one expansion may generate thousands of states that each cost an evaluation.
      if (auto limit = guard_.check([this] { return memory_bytes(); })) {
        outcome.status = *limit;
        return outcome;
      }
      const std::int64_t g = g_[state] + op_cost(op);
      if (g >= config_.cost_bound) {
        ++bound_pruned_;
        continue;
      }
      bool is_new = false;
      const StateId next = generate(state, op, is_new);
      if (next == no_state) continue;
      if (!is_new) {
        if (!config_.reopen || g >= g_[next]) continue;
        closed_.resize(registry_.size(), 0);
        closed_[next] = 0;  // reopened
      }
      set_node(next, state, op, g);
      if (config_.goal_test_at_generation && task_.is_goal(registry_.get(next))) return solved(next);
      ++stats_.evaluated;
      const bool alive = evaluator_.evaluate(registry_.get(next), registry_.get(state), g, key);
      if (guard_.expired()) return time_limit();
      if (!alive) continue;
      if (config_.reopen) key[2] = g;  // A* keys end in g, which also marks stale entries
      push({key, sequence_++, next, 0, 0}, preferred_mask_[op], g);
    }
    for (std::uint32_t op : preferred_ops) preferred_mask_[op] = false;
  }
}

Outcome BestFirstSearch::run_lazy() {
  Outcome outcome;
  transition_.initial_state(scratch_.data());
  const StateId root = add_root(scratch_.data());
  if (root == no_state) {
    outcome.message = "the pruner rejects the initial state";
    return outcome;
  }
  // Entries stand for (parent, operator) pairs keyed by the parent's evaluation; the root is an entry of its own.
  open_.push({Key{}, sequence_++, root, 0, 0});
  std::vector<std::uint32_t> preferred_ops;
  while (true) {
    if (auto limit = guard_.check([this] { return memory_bytes(); })) {
      outcome.status = *limit;
      return outcome;
    }
    Entry entry{};
    std::uint32_t op = no_operator;
    if (!pop(entry, op)) return exhausted();
    StateId state = entry.state;
    if (op != no_operator) {
      const std::int64_t g = g_[entry.state] + op_cost(op);
      if (g >= config_.cost_bound) {
        ++bound_pruned_;
        continue;
      }
      bool is_new = false;
      state = generate(entry.state, op, is_new);
      if (state == no_state) continue;
      if (!is_new) continue;  // lazy search without reopening: the first path to a state is kept
      set_node(state, entry.state, op, g);
    }
    closed_.resize(registry_.size(), 0);
    if (closed_[state] != 0) continue;
    closed_[state] = 1;
    if (task_.is_goal(registry_.get(state))) return solved(state);
    Key key{};
    ++stats_.evaluated;
    const Word* parent = op == no_operator ? nullptr : registry_.get(entry.state);
    const bool alive = evaluator_.evaluate(registry_.get(state), parent, g_[state], key);
    if (guard_.expired()) return time_limit();
    if (!alive) continue;
    ++stats_.expanded;
    if (key[0] < best_key0_) {
      if (best_key0_ != std::numeric_limits<std::int64_t>::max()) preferred_priority_ += 1000;
      best_key0_ = key[0];
    }
    preferred_ops.assign(evaluator_.preferred().begin(), evaluator_.preferred().end());
    for (std::uint32_t preferred : preferred_ops) preferred_mask_[preferred] = true;
    collect_applicable(registry_.get(state));
    push_successors(state, key);
    for (std::uint32_t preferred : preferred_ops) preferred_mask_[preferred] = false;
  }
}

}  // namespace artiplan::search::detail
