#include "search/engine_base.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace artiplan::search::detail {

LimitGuard::LimitGuard(const Limits& limits, Observer* observer, Statistics& statistics)
    : start_(Clock::now()),
      time_limit_(limits.time_seconds),
      memory_limit_bytes_(limits.memory_mib * 1024ULL * 1024ULL),
      memory_baseline_bytes_(limits.memory_baseline_bytes),
      observer_(observer),
      statistics_(statistics),
      last_check_(start_),
      last_progress_(start_) {}

std::size_t resident_bytes() {
  std::FILE* file = std::fopen("/proc/self/statm", "r");
  if (file == nullptr) return 0;
  unsigned long size = 0, resident = 0;
  const int read = std::fscanf(file, "%lu %lu", &size, &resident);
  std::fclose(file);
  if (read != 2) return 0;
  return static_cast<std::size_t>(resident) * static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
}

double LimitGuard::elapsed() const {
  return std::chrono::duration<double>(Clock::now() - start_).count();
}

bool LimitGuard::take_turn(Clock::time_point now) {
  if (!pause_ || now < slice_end_ || expired_) return true;
  slice_end_ = Clock::time_point::max();  // the scheduler sets the next one
  if (pause_()) return true;
  expired_ = true;
  return false;
}

bool LimitGuard::out_of_time() {
  if (expired_) return true;
  const Clock::time_point now = Clock::now();
  if (!take_turn(now)) return true;
  if (std::chrono::duration<double>(Clock::now() - start_).count() >= time_limit_) expired_ = true;
  return expired_;
}

std::optional<Status> LimitGuard::check_now(std::size_t bytes_in_use) {
  const std::size_t bytes = bytes_in_use + retained_bytes;
  last_engine_bytes_ = bytes_in_use;
  statistics_.peak_memory_bytes = std::max(statistics_.peak_memory_bytes, bytes);
  if (!take_turn(Clock::now())) return Status::time_limit;
  const Clock::time_point now = Clock::now();
  // Aim at one clock read every 0.1-1 ms: calls that take long (an expansion whose successors need costly
  // heuristic values) are checked one by one, cheap ones in batches of up to 256.
  const auto since = now - last_check_;
  if (since > std::chrono::milliseconds(1))
    interval_ = 1;
  else if (since < std::chrono::microseconds(100) && interval_ < 256)
    interval_ *= 2;
  last_check_ = now;
  next_check_ = calls_ + interval_;
  if (observer_ != nullptr && now - last_progress_ > std::chrono::seconds(1)) {
    last_progress_ = now;
    observer_->on_progress(statistics_);
  }
  if (expired_ || std::chrono::duration<double>(now - start_).count() >= time_limit_) {
    expired_ = true;
    return Status::time_limit;
  }
  if (memory_limit_bytes_ == 0) return std::nullopt;
  // The resident set, read every 10 ms at most (a read costs a few microseconds).
  if (now - last_resident_read_ > std::chrono::milliseconds(10) || resident_bytes_ == 0) {
    last_resident_read_ = now;
    resident_bytes_ = resident_bytes();
    statistics_.peak_resident_bytes = std::max(statistics_.peak_resident_bytes, resident_bytes_);
  }
  // Stop before the limit: pools grow by doubling between two checks, so stop when one more doubling of the
  // engine's data on top of what the process holds would reach it. The engine's data counts as held at least:
  // pages freed earlier in the process and reused by the engine do not grow the resident set.
  const std::size_t held = resident_bytes_ > memory_baseline_bytes_ ? resident_bytes_ - memory_baseline_bytes_ : 0;
  const std::size_t counted = resident_bytes_ != 0 ? std::max(held, bytes) + bytes : 2 * bytes;
  if (counted >= memory_limit_bytes_) return Status::memory_limit;
  return std::nullopt;
}

SearchBase::SearchBase(const CompiledTask& task, const SuccessorGenerator& generator, const SearchOptions& options,
                       LimitGuard& guard)
    : task_(task),
      generator_(generator),
      options_(options),
      guard_(guard),
      stats_(guard.statistics()),
      transition_(task),
      registry_(task.layout.words()),
      scratch_(task.layout.words()),
      view_(task),
      unit_cost_(!task.task.has_action_costs()) {}

SearchBase::~SearchBase() {
  const std::uint64_t states = registry_.size();
  if (states == 0 || states < stats_.states) return;
  stats_.states = states;
  const std::size_t registry = registry_.memory_bytes();
  const std::size_t total = std::max(guard_.last_engine_bytes(), base_memory_bytes());
  stats_.bytes_per_state = static_cast<double>(registry) / static_cast<double>(states);
  stats_.bytes_per_node = static_cast<double>(total > registry ? total - registry : 0) / static_cast<double>(states);
}

void SearchBase::grow_nodes() {
  const std::size_t n = registry_.size();
  if (parent_.size() >= n) return;
  parent_.resize(n, no_state);
  parent_op_.resize(n, 0);
  g_.resize(n, 0);
}

StateId SearchBase::add_root(const Word* state) {
  if (options_.pruner) {
    view_.reset(state);
    if (!options_.pruner(view_)) {
      ++stats_.pruned;
      return no_state;
    }
  }
  const StateId id = registry_.insert(state).first;
  grow_nodes();
  parent_[id] = no_state;
  g_[id] = 0;
  return id;
}

StateId SearchBase::generate(StateId parent, std::uint32_t op, bool& is_new) {
  transition_.apply(registry_.get(parent), op, scratch_.data());
  // A root is stored as it is; every other state is canonical, so its successors start from it.
  if (symmetry_ != nullptr)
    symmetry_->canonicalise(scratch_.data(), symmetry_workspace_, nullptr,
                            parent_[parent] == no_state ? nullptr : registry_.get(parent));
  ++stats_.generated;
  if (symmetry_ != nullptr && symmetry_workspace_.dead_end) {  // no plan passes through it
    ++stats_.pruned;
    is_new = false;
    return no_state;
  }
  const StateId known = registry_.find(scratch_.data());
  if (known != no_state) {
    is_new = false;
    return known;
  }
  if (options_.pruner) {
    view_.reset(scratch_.data());
    if (!options_.pruner(view_)) {
      ++stats_.pruned;
      is_new = false;
      return no_state;
    }
  }
  const StateId id = registry_.insert(scratch_.data()).first;
  grow_nodes();
  is_new = true;
  return id;
}

void SearchBase::collect_applicable(const Word* state) {
  generator_.applicable(state, applicable_);
  if (symmetry_ != nullptr) symmetry_->drop_symmetric_operators(state, applicable_, symmetry_workspace_);
}

void SearchBase::set_node(StateId state, StateId parent, std::uint32_t op, std::int64_t g) {
  parent_[state] = parent;
  parent_op_[state] = op;
  g_[state] = g;
}

std::vector<std::uint32_t> SearchBase::extract_plan(StateId goal) const {
  std::vector<std::uint32_t> plan;
  std::vector<const Word*> states{registry_.get(goal)};
  for (StateId s = goal; parent_[s] != no_state; s = parent_[s]) {
    plan.push_back(parent_op_[s]);
    states.push_back(registry_.get(parent_[s]));
  }
  std::reverse(plan.begin(), plan.end());
  if (symmetry_ == nullptr || symmetry_->empty()) return plan;  // idle variables cleared: the same steps apply
  std::reverse(states.begin(), states.end());
  return symmetry_->original_plan(states, plan, symmetry_workspace_.clearing);
}

std::int64_t plan_cost(const CompiledTask& task, const std::vector<std::uint32_t>& plan) {
  std::int64_t cost = 0;
  for (std::uint32_t op : plan) cost += task.task.has_action_costs() ? task.operators[op].cost : 1;
  return cost;
}

std::int64_t SearchBase::plan_cost(const std::vector<std::uint32_t>& plan) const {
  return detail::plan_cost(task_, plan);
}

void collect_true_facts(const CompiledTask& task, const Word* state, std::vector<task::FactId>& out) {
  out.clear();
  const auto num_vars = static_cast<std::uint32_t>(task.domain_size.size());
  for (std::uint32_t v = 0; v < num_vars; ++v) {
    const task::FactId f = task.atom_fact[task.atom_offset[v] + task.layout.get(state, v)];
    if (f != CompiledTask::no_fact) out.push_back(f);
  }
}

void SearchBase::collect_true_facts(const Word* state) {
  detail::collect_true_facts(task_, state, true_facts_);
}

std::size_t SearchBase::base_memory_bytes() const {
  return registry_.memory_bytes() + parent_.capacity() * 4 + parent_op_.capacity() * 4 + g_.capacity() * 8 +
         generator_.memory_bytes();
}

}  // namespace artiplan::search::detail
