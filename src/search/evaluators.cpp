#include "search/evaluators.hpp"

#include <cmath>

#include "search/transition.hpp"

namespace artiplan::search::detail {

bool GreedyEvaluator::evaluate(const Word* state, const Word* /*parent*/, std::int64_t /*g*/, Key& key) {
  collect_true_facts(task_, state, facts_);
  const std::int64_t h = heuristic_.evaluate(facts_);
  if (h == Heuristic::dead_end) return false;
  key = {h, 0, 0};
  return true;
}

bool AStarEvaluator::evaluate(const Word* state, const Word* /*parent*/, std::int64_t g, Key& key) {
  collect_true_facts(task_, state, facts_);
  const std::int64_t h = heuristic_.evaluate(facts_);
  if (h == Heuristic::dead_end || g + h >= prune_at_) return false;
  const std::int64_t weighted =
      weight_ == 1.0 ? h : static_cast<std::int64_t>(std::llround(weight_ * static_cast<double>(h)));
  key = {g + weighted, h, 0};
  return true;
}

WidthEvaluator::WidthEvaluator(const CompiledTask& task, int width, std::vector<Assignment> relaxed_plan_atoms)
    : task_(task), novelty_(task, width), relaxed_plan_atoms_(std::move(relaxed_plan_atoms)) {}

std::uint64_t WidthEvaluator::partition(const Word* state) const {
  const auto unmet = static_cast<std::uint64_t>(task_.unsatisfied_goals(state));
  std::uint64_t relaxed = 0;
  for (const Assignment& a : relaxed_plan_atoms_) relaxed += task_.layout.get(state, a.var) == a.value ? 1 : 0;
  return (unmet << 32) | relaxed;
}

bool WidthEvaluator::evaluate(const Word* state, const Word* parent, std::int64_t /*g*/, Key& key) {
  const std::uint64_t here = partition(state);
  // A parent is evaluated before its successors, so every atom and pair of its own is in its partition's
  // table: in the same partition only those touching a changed variable can be new (the same novelty and the
  // same table as a full count, for about changed x variables tests instead of variables² / 2).
  const std::vector<std::uint32_t>* changed = nullptr;
  if (parent != nullptr && partition(parent) == here) {
    NoveltyTable::changed_variables(task_, parent, state, changed_);
    changed = &changed_;
  }
  const auto unmet = static_cast<std::int64_t>(here >> 32), relaxed = static_cast<std::int64_t>(here & 0xFFFFFFFFU);
  key = {novelty_.evaluate(here, state, changed), unmet, -relaxed};
  return true;
}

AgendaEvaluator::AgendaEvaluator(const CompiledTask& task, std::vector<std::vector<Condition>> stages, int width)
    : task_(task), stages_(std::move(stages)), novelty_(task, width) {}

bool AgendaEvaluator::evaluate(const Word* state, const Word* /*parent*/, std::int64_t /*g*/, Key& key) {
  std::size_t progress = 0;
  std::int64_t unmet_in_next = 0;
  while (progress < stages_.size()) {
    unmet_in_next = 0;
    for (const Condition& c : stages_[progress]) unmet_in_next += task_.satisfied(state, c) ? 0 : 1;
    if (unmet_in_next > 0) break;
    ++progress;
  }
  const std::int64_t left = static_cast<std::int64_t>(stages_.size() - progress);
  const std::uint64_t partition =
      (static_cast<std::uint64_t>(progress) << 32) | static_cast<std::uint64_t>(unmet_in_next);
  key = {left, novelty_.evaluate(partition, state), static_cast<std::int64_t>(task_.unsatisfied_goals(state))};
  return true;
}

std::vector<Assignment> initial_relaxed_plan_atoms(const CompiledTask& task, Heuristic* heuristic) {
  std::vector<Assignment> atoms;
  if (heuristic == nullptr) return atoms;
  Transition transition(task);
  std::vector<Word> initial(task.layout.words());
  transition.initial_state(initial.data());
  std::vector<task::FactId> facts;
  collect_true_facts(task, initial.data(), facts);
  if (heuristic->evaluate(facts) == Heuristic::dead_end) return atoms;
  for (task::FactId f : heuristic->relaxed_plan_facts()) {
    const task::FactInfo& info = task.task.fact(f);
    atoms.push_back({info.variable, info.value});
  }
  return atoms;
}

}  // namespace artiplan::search::detail
