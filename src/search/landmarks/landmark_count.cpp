#include "search/landmarks/landmark_count.hpp"

#include "artiplan/search/heuristic.hpp"

namespace artiplan::search::landmarks {

LandmarkCount::LandmarkCount(const detail::CompiledTask& task, const LandmarkGraph& graph, bool unit_costs)
    : task_(task),
      graph_(graph),
      unit_costs_(unit_costs),
      words_(static_cast<std::uint32_t>((graph.size() + 63) / 64)),
      achievable_(graph.size()),
      needed_(graph.size()),
      applicable_mask_(task.operators.size()),
      preferred_mask_(task.operators.size()) {
  begin_.push_back(0);
  for (std::uint32_t i = 0; i < graph.size(); ++i) {
    bool derived = false;
    for (task::FactId f : graph.landmark(i).facts) {
      const task::FactInfo& fact = task.task.fact(f);
      var_.push_back(fact.variable);
      value_.push_back(fact.value);
      derived = derived || fact.derived;
    }
    begin_.push_back(static_cast<std::uint32_t>(var_.size()));
    // Achieved by an operator, or derived (min_cost 0 without operator achievers means an axiom adds it).
    achievable_[i] = !graph.landmark(i).achievers.empty() || derived ? 1 : 0;
  }
  if (words_ == 0) words_ = 1;
}

void LandmarkCount::initial(const Word* state, std::uint64_t* accepted) const {
  for (std::uint32_t w = 0; w < words_; ++w) accepted[w] = 0;
  for (std::uint32_t i = 0; i < graph_.size(); ++i)
    if (graph_.landmark(i).parents.empty() && holds(state, i)) accepted[i >> 6] |= std::uint64_t{1} << (i & 63);
}

void LandmarkCount::progress(const std::uint64_t* parent, const Word* state, std::uint64_t* out) const {
  for (std::uint32_t w = 0; w < words_; ++w) out[w] = parent[w];
  for (std::uint32_t i = 0; i < graph_.size(); ++i) {
    if (test(parent, i) || !holds(state, i)) continue;
    bool ready = true;
    for (std::uint32_t o : graph_.landmark(i).parents)
      if (!test(parent, graph_.orderings()[o].from)) {
        ready = false;
        break;
      }
    if (ready) out[i >> 6] |= std::uint64_t{1} << (i & 63);
  }
}

std::int64_t LandmarkCount::evaluate(const Word* state, const std::uint64_t* accepted) {
  last_accepted_ = accepted;
  std::int64_t h = 0;
  for (std::uint32_t i = 0; i < graph_.size(); ++i) {
    const Landmark& l = graph_.landmark(i);
    bool needed = false;
    if (!test(accepted, i)) {
      needed = true;
    } else if (!holds(state, i)) {
      needed = l.goal;
      for (std::uint32_t o = 0; o < l.children.size() && !needed; ++o) {
        const Ordering& ordering = graph_.orderings()[l.children[o]];
        needed = ordering.kind == OrderingKind::greedy_necessary && !test(accepted, ordering.to);
      }
    }
    needed_[i] = needed ? 1 : 0;
    if (!needed) continue;
    // Only a goal proves a dead end: a landmark not accepted may have been reached already (acceptance waits
    // for the predecessors), so the facts required again for it may never be needed.
    if (l.goal && !achievable_[i] && !holds(state, i)) return Heuristic::dead_end;
    h += unit_costs_ ? 1 : l.min_cost;
  }
  return h;
}

bool LandmarkCount::literal_holds(const Word* state, const task::Literal& l) const {
  const task::FactInfo& fact = task_.task.fact(l.fact);
  return (task_.layout.get(state, fact.variable) == fact.value) == l.positive;
}

void LandmarkCount::preferred(const Word* state, std::span<const std::uint32_t> applicable,
                              std::vector<std::uint32_t>& out) {
  out.clear();
  if (last_accepted_ == nullptr) return;
  for (std::uint32_t op : applicable) applicable_mask_[op] = 1;
  // Achievers of simple landmarks first; those of disjunctive ones only when there are none (Fast Downward's
  // rule: a disjunction is the weaker hint).
  for (const bool disjunctive : {false, true}) {
    if (disjunctive && !out.empty()) break;
    for (std::uint32_t i = 0; i < graph_.size(); ++i) {
      if (!needed_[i] || holds(state, i)) continue;
      const Landmark& l = graph_.landmark(i);
      if (l.disjunctive() != disjunctive) continue;
      bool leaf = true;
      for (std::uint32_t o : l.parents)
        if (!test(last_accepted_, graph_.orderings()[o].from)) {
          leaf = false;
          break;
        }
      if (!leaf) continue;
      for (const Achiever& a : l.achievers) {
        if (!applicable_mask_[a.op] || preferred_mask_[a.op]) continue;
        if (a.effect != Achiever::no_effect) {
          bool fires = true;
          for (const task::Literal& c : task_.task.effect(a.effect).condition)
            if (!literal_holds(state, c)) {
              fires = false;
              break;
            }
          if (!fires) continue;
        }
        preferred_mask_[a.op] = 1;
        out.push_back(a.op);
      }
    }
  }
  for (std::uint32_t op : applicable) applicable_mask_[op] = 0;
  for (std::uint32_t op : out) preferred_mask_[op] = 0;
}

}  // namespace artiplan::search::landmarks
