// Invariant synthesis, checked on the ground task.
//
// An invariant candidate is a set of parts; a part names a fluent predicate, which of its argument
// positions carry the invariant's parameters (in order) and at most one "counted" position. For every
// value of the parameters, at most one atom of the candidate may hold. The proof is by induction over
// the ground operators: assume the invariant in the state before; every add of a candidate fact must be
// guarded by a fact of the same instance that the precondition or the effect's own condition makes true
// and that the same effect (or the operator unconditionally) deletes; and all adds guarded by the same
// fact must add the same fact. Then two adds can only fire together when they are the same add, because
// their guards would both be true. This is what lets conditional effects such as "(when (angle-joint a3
// js) (and (not (angle-joint a3 js)) (angle-joint a4 js)))" keep "each joint has one angle".

#include "task/mutex.hpp"

#include <algorithm>
#include <deque>
#include <set>
#include <unordered_map>

namespace artiplan::task::detail {
namespace {

constexpr std::uint32_t none = UINT32_MAX;
constexpr std::size_t max_candidates = 400;

struct Part {
  PredicateId predicate = 0;
  std::vector<std::uint8_t> params;  // argument position of each invariant parameter
  int counted = -1;                  // the argument position that varies inside an instance, or none
  friend auto operator<=>(const Part&, const Part&) = default;
};

using Candidate = std::vector<Part>;  // sorted by predicate

struct AddEvent {
  std::uint32_t instance;
  FactId guard;
  FactId added;
  std::int64_t scope;  // -1: unconditional, else the effect index
};

class InvariantFinder {
 public:
  InvariantFinder(const LiftedTask& lifted, const AtomTable& table, const GroundTask& task)
      : lifted_(lifted), table_(table), task_(task) {
    const std::size_t n = task.fact_atom.size();
    fact_instance_.assign(n, none);
    facts_of_.resize(lifted.predicates.size());
    for (FactId f = 0; f < n; ++f)
      if (!task.fact_derived[f]) facts_of_[predicate(f)].push_back(f);
    ops_of_.resize(lifted.predicates.size());
    for (std::uint32_t o = 0; o < task.operators.size(); ++o) {
      const GroundTask::Operator& op = task.operators[o];
      auto visit = [&](std::uint32_t begin, std::uint32_t end) {
        for (std::uint32_t k = begin; k < end; ++k) {
          std::vector<std::uint32_t>& list = ops_of_[predicate(task.lists[k])];
          if (list.empty() || list.back() != o) list.push_back(o);
        }
      };
      visit(op.add_begin, op.del_end);
      for (std::uint32_t e = op.effects_begin; e < op.effects_end; ++e)
        visit(task.effects[e].add_begin, task.effects[e].del_end);
      if (op.maps_begin == op.maps_end) continue;
      // A fact map's pairs share one predicate; operators with the same list share the answer.
      auto [it, fresh] = list_predicates_.try_emplace(op.maps_begin);
      if (fresh) {
        for (std::uint32_t k = op.maps_begin; k < op.maps_end; ++k)
          it->second.push_back(predicate(task.map_pairs[task.fact_maps[task.map_lists[k]].pairs_begin].first));
        std::sort(it->second.begin(), it->second.end());
        it->second.erase(std::unique(it->second.begin(), it->second.end()), it->second.end());
      }
      for (PredicateId p : it->second) {
        std::vector<std::uint32_t>& list = ops_of_[p];
        if (list.empty() || list.back() != o) list.push_back(o);
      }
    }
    initial_.assign(n, false);
    for (FactId f : task.initial) initial_[f] = true;
  }

  std::vector<MutexGroup> run(MutexStatistics* statistics) {
    std::deque<Candidate> queue;
    std::set<Candidate> seen;
    for (PredicateId p = 0; p < lifted_.predicates.size(); ++p) {
      if (lifted_.predicates[p].kind != PredicateKind::fluent || ops_of_[p].empty()) continue;
      const std::uint32_t arity = lifted_.predicates[p].arity;
      for (int counted = -1; counted < static_cast<int>(arity); ++counted) {
        Part part{p, {}, counted};
        for (std::uint32_t pos = 0; pos < arity; ++pos)
          if (static_cast<int>(pos) != counted) part.params.push_back(static_cast<std::uint8_t>(pos));
        Candidate c{part};
        if (seen.insert(c).second) queue.push_back(std::move(c));
      }
    }
    std::vector<Group> groups;
    std::size_t checked = 0;
    while (!queue.empty() && checked < max_candidates) {
      Candidate candidate = std::move(queue.front());
      queue.pop_front();
      ++checked;
      std::vector<Candidate> refinements;
      if (prove(candidate, groups, refinements)) {
        if (statistics != nullptr) ++statistics->proven;
      }
      for (Candidate& r : refinements)
        if (seen.insert(r).second) queue.push_back(std::move(r));
    }
    if (statistics != nullptr) statistics->candidates = checked;
    return choose(groups);
  }

 private:
  struct Group {
    std::vector<FactId> facts;
    bool exactly_one = false;
    std::string name;
  };

  [[nodiscard]] PredicateId predicate(FactId f) const { return table_.predicate(task_.fact_atom[f]); }
  [[nodiscard]] const std::uint32_t* args(FactId f) const { return table_.args(task_.fact_atom[f]); }
  [[nodiscard]] std::uint32_t instance(FactId f) const { return fact_instance_[f]; }

  /// Proves `candidate` or fails; on success its instances (with two facts or more) go to `groups`.
  bool prove(const Candidate& candidate, std::vector<Group>& groups, std::vector<Candidate>& refinements) {
    // Number the instances: one per distinct parameter tuple.
    std::unordered_map<std::vector<std::uint32_t>, std::uint32_t, GroundAtomHash> ids;
    std::vector<std::vector<std::uint32_t>> tuples;
    std::vector<FactId> touched;
    for (const Part& part : candidate) {
      for (FactId f : facts_of_[part.predicate]) {
        std::vector<std::uint32_t> tuple;
        for (std::uint8_t pos : part.params) tuple.push_back(args(f)[pos]);
        auto [it, inserted] = ids.try_emplace(tuple, static_cast<std::uint32_t>(tuples.size()));
        if (inserted) tuples.push_back(std::move(tuple));
        fact_instance_[f] = it->second;
        touched.push_back(f);
      }
    }
    struct Reset {
      std::vector<std::uint32_t>& v;
      std::vector<FactId>& facts;
      ~Reset() {
        for (FactId f : facts) v[f] = none;
      }
    } reset{fact_instance_, touched};

    map_instance_.assign(task_.fact_maps.size(), unknown_map);
    list_info_.clear();
    const std::size_t num_instances = tuples.size();
    std::vector<std::uint32_t> initial_count(num_instances, 0);
    for (FactId f : touched)
      if (initial_[f] && ++initial_count[instance(f)] > 1) return false;
    std::vector<bool> may_empty(num_instances, false);

    std::vector<std::uint32_t> ops;
    for (const Part& part : candidate)
      ops.insert(ops.end(), ops_of_[part.predicate].begin(), ops_of_[part.predicate].end());
    std::sort(ops.begin(), ops.end());
    ops.erase(std::unique(ops.begin(), ops.end()), ops.end());
    for (std::uint32_t o : ops)
      if (!check_operator(o, candidate, tuples, may_empty, refinements)) return false;

    std::vector<Group> found(num_instances);
    for (FactId f : touched) found[instance(f)].facts.push_back(f);
    for (std::uint32_t i = 0; i < num_instances; ++i) {
      if (found[i].facts.size() < 2) continue;
      Group& g = found[i];
      std::sort(g.facts.begin(), g.facts.end());
      g.exactly_one = initial_count[i] == 1 && !may_empty[i];
      g.name = describe(candidate.front(), tuples[i]) + (candidate.size() > 1 ? " ..." : "");
      groups.push_back(std::move(g));
    }
    return true;
  }

  std::string describe(const Part& part, const std::vector<std::uint32_t>& tuple) const {
    const Predicate& p = lifted_.predicates[part.predicate];
    std::vector<std::string> args(p.arity, "*");
    for (std::size_t i = 0; i < part.params.size(); ++i) args[part.params[i]] = lifted_.objects[tuple[i]];
    std::string out = "(" + p.name;
    for (const std::string& a : args) out += " " + a;
    return out + ")";
  }

  bool check_operator(std::uint32_t o, const Candidate& candidate,
                      const std::vector<std::vector<std::uint32_t>>& tuples, std::vector<bool>& may_empty,
                      std::vector<Candidate>& refinements) {
    const GroundTask::Operator& op = task_.operators[o];
    const auto& lists = task_.lists;
    auto deleted_in = [&](FactId g, std::uint32_t begin, std::uint32_t end) {
      return std::binary_search(lists.begin() + begin, lists.begin() + end, g);
    };
    // The guard of an add: a true fact of the same instance that is deleted along with the add.
    auto find_guard = [&](FactId f, std::uint32_t inst, std::uint32_t cond_begin, std::uint32_t cond_end,
                          std::uint32_t del_begin, std::uint32_t del_end) -> FactId {
      auto try_range = [&](std::uint32_t begin, std::uint32_t end) -> FactId {
        for (std::uint32_t k = begin; k < end; ++k) {
          const Literal& l = task_.literals[k];
          if (!l.positive || task_.fact_derived[l.fact] || instance(l.fact) != inst) continue;
          if (l.fact == f || deleted_in(l.fact, op.del_begin, op.del_end) || deleted_in(l.fact, del_begin, del_end))
            return l.fact;
        }
        return none;
      };
      const FactId g = try_range(op.pre_begin, op.pre_end);
      return g != none ? g : try_range(cond_begin, cond_end);
    };

    events_.clear();
    deletes_.clear();
    auto collect = [&](std::int64_t scope, std::uint32_t cond_begin, std::uint32_t cond_end, std::uint32_t add_begin,
                       std::uint32_t add_end, std::uint32_t del_begin, std::uint32_t del_end) {
      for (std::uint32_t k = add_begin; k < add_end; ++k) {
        const FactId f = lists[k];
        const std::uint32_t inst = instance(f);
        if (inst == none) continue;
        const FactId guard = find_guard(f, inst, cond_begin, cond_end, del_begin, del_end);
        if (guard == none) {
          suggest(candidate, tuples[inst], cond_begin, cond_end, del_begin, del_end, op, refinements);
          return false;
        }
        events_.push_back(AddEvent{inst, guard, f, scope});
      }
      for (std::uint32_t k = del_begin; k < del_end; ++k)
        if (instance(lists[k]) != none) deletes_.emplace_back(instance(lists[k]), scope);
      return true;
    };
    if (!collect(-1, 0, 0, op.add_begin, op.add_end, op.del_begin, op.del_end)) return false;
    for (std::uint32_t e = op.effects_begin; e < op.effects_end; ++e) {
      const GroundTask::Effect& eff = task_.effects[e];
      if (!collect(e, eff.cond_begin, eff.cond_end, eff.add_begin, eff.add_end, eff.del_begin, eff.del_end))
        return false;
    }
    if (op.maps_begin != op.maps_end && !collect_maps(op, candidate, tuples, refinements)) return false;
    std::sort(events_.begin(), events_.end(), [](const AddEvent& a, const AddEvent& b) {
      return a.instance != b.instance ? a.instance < b.instance : a.guard < b.guard;
    });
    for (std::size_t k = 1; k < events_.size(); ++k)
      if (events_[k].instance == events_[k - 1].instance && events_[k].guard == events_[k - 1].guard &&
          events_[k].added != events_[k - 1].added)
        return false;  // two different adds under the same guard
    // "Exactly one" survives a delete only when an add of the same instance always comes with it.
    for (const auto& [inst, scope] : deletes_) {
      bool balanced = false;
      auto first = std::lower_bound(events_.begin(), events_.end(), inst,
                                    [](const AddEvent& a, std::uint32_t i) { return a.instance < i; });
      for (auto it = first; it != events_.end() && it->instance == inst && !balanced; ++it)
        balanced = it->scope == -1 || it->scope == scope;
      if (!balanced) may_empty[inst] = true;
    }
    return true;
  }

  static constexpr std::uint32_t unknown_map = UINT32_MAX - 1;  // map_instance_: not computed yet
  static constexpr std::uint32_t mixed_map = UINT32_MAX - 2;    // map_instance_: not within one instance

  /// The instance that all facts of a fact map belong to, none when no fact does, mixed_map otherwise.
  std::uint32_t map_instance(std::uint32_t m) {
    if (map_instance_[m] != unknown_map) return map_instance_[m];
    const GroundTask::FactMap& map = task_.fact_maps[m];
    std::uint32_t inst = instance(task_.map_pairs[map.pairs_begin].first);
    for (std::uint32_t k = map.pairs_begin; k < map.pairs_end && inst != mixed_map; ++k)
      if (instance(task_.map_pairs[k].first) != inst || instance(task_.map_pairs[k].second) != inst) inst = mixed_map;
    return map_instance_[m] = inst;
  }

  /// The fact maps of an operator. A map within one instance keeps the invariant by itself: each pair is
  /// guarded by its own source, which it deletes, and a map has one target per source. So an operator's maps
  /// only need a closer look when one leaves its instance, two share an instance, or another effect of the
  /// operator touches theirs; then every pair is checked as the conditional effect it stands for.
  bool collect_maps(const GroundTask::Operator& op, const Candidate& candidate,
                    const std::vector<std::vector<std::uint32_t>>& tuples, std::vector<Candidate>& refinements) {
    auto [it, fresh] = list_info_.try_emplace(op.maps_begin);
    ListInfo& info = it->second;
    if (fresh) {
      for (std::uint32_t k = op.maps_begin; k < op.maps_end && !info.mixed; ++k) {
        const std::uint32_t inst = map_instance(task_.map_lists[k]);
        if (inst == mixed_map) info.mixed = true;
        if (inst != none) info.instances.push_back(inst);
      }
      std::sort(info.instances.begin(), info.instances.end());
      for (std::size_t k = 1; k < info.instances.size(); ++k)
        info.mixed = info.mixed || info.instances[k] == info.instances[k - 1];
    }
    bool separate = !info.mixed;
    auto shared = [&](std::uint32_t inst) {
      return std::binary_search(info.instances.begin(), info.instances.end(), inst);
    };
    for (const AddEvent& event : events_) separate = separate && !shared(event.instance);
    for (const auto& [inst, scope] : deletes_) separate = separate && !shared(inst);
    if (separate) return true;

    const auto& lists = task_.lists;
    std::int64_t scope = static_cast<std::int64_t>(task_.effects.size());
    for (std::uint32_t k = op.maps_begin; k < op.maps_end; ++k) {
      const GroundTask::FactMap& map = task_.fact_maps[task_.map_lists[k]];
      for (std::uint32_t q = map.pairs_begin; q < map.pairs_end; ++q, ++scope) {
        const auto [from, to] = task_.map_pairs[q];
        if (instance(from) != none) deletes_.emplace_back(instance(from), scope);
        const std::uint32_t inst = instance(to);
        if (inst == none) continue;
        FactId guard = none;
        for (std::uint32_t p = op.pre_begin; p < op.pre_end && guard == none; ++p) {
          const Literal& l = task_.literals[p];
          if (!l.positive || task_.fact_derived[l.fact] || instance(l.fact) != inst) continue;
          if (l.fact == to || l.fact == from ||
              std::binary_search(lists.begin() + op.del_begin, lists.begin() + op.del_end, l.fact))
            guard = l.fact;
        }
        if (guard == none && instance(from) == inst) guard = from;
        if (guard == none) {
          suggest(candidate, tuples[inst], 0, 0, 0, 0, op, refinements);
          return false;
        }
        events_.push_back(AddEvent{inst, guard, to, scope});
      }
    }
    return true;
  }

  /// New candidates: the candidate plus a part for a deleted, guaranteed-true fact whose arguments carry
  /// the instance's parameters (Helmert's refinement of an unbalanced add).
  void suggest(const Candidate& candidate, const std::vector<std::uint32_t>& tuple, std::uint32_t cond_begin,
               std::uint32_t cond_end, std::uint32_t del_begin, std::uint32_t del_end, const GroundTask::Operator& op,
               std::vector<Candidate>& refinements) const {
    auto true_before = [&](FactId g) {
      for (std::uint32_t k = op.pre_begin; k < op.pre_end; ++k)
        if (task_.literals[k].fact == g && task_.literals[k].positive) return true;
      for (std::uint32_t k = cond_begin; k < cond_end; ++k)
        if (task_.literals[k].fact == g && task_.literals[k].positive) return true;
      return false;
    };
    auto consider = [&](FactId g) {
      if (task_.fact_derived[g] || !true_before(g)) return;
      const PredicateId p = predicate(g);
      for (const Part& part : candidate)
        if (part.predicate == p) return;
      const std::uint32_t arity = lifted_.predicates[p].arity;
      const std::size_t k = tuple.size();
      if (arity != k && arity != k + 1) return;
      // every injective choice of positions holding the parameters, in order
      std::vector<std::uint8_t> positions;
      std::vector<bool> used(arity, false);
      auto search = [&](auto& self, std::size_t i) -> void {
        if (i == k) {
          Part part{p, positions, -1};
          for (std::uint32_t pos = 0; pos < arity; ++pos)
            if (!used[pos]) part.counted = static_cast<int>(pos);
          Candidate refined = candidate;
          refined.push_back(part);
          std::sort(refined.begin(), refined.end());
          refinements.push_back(std::move(refined));
          return;
        }
        for (std::uint32_t pos = 0; pos < arity; ++pos) {
          if (used[pos] || args(g)[pos] != tuple[i]) continue;
          used[pos] = true;
          positions.push_back(static_cast<std::uint8_t>(pos));
          self(self, i + 1);
          positions.pop_back();
          used[pos] = false;
        }
      };
      search(search, 0);
    };
    for (std::uint32_t k = op.del_begin; k < op.del_end; ++k) consider(task_.lists[k]);
    for (std::uint32_t k = del_begin; k < del_end; ++k) consider(task_.lists[k]);
  }

  /// Greedy cover: biggest groups first, each fact in one group; a group that lost facts to an earlier
  /// one needs a "none of them" value.
  static std::vector<MutexGroup> choose(std::vector<Group>& groups) {
    std::stable_sort(groups.begin(), groups.end(),
                     [](const Group& a, const Group& b) { return a.facts.size() > b.facts.size(); });
    std::vector<MutexGroup> out;
    std::set<FactId> covered;
    for (Group& g : groups) {
      MutexGroup m;
      for (FactId f : g.facts)
        if (!covered.count(f)) m.facts.push_back(f);
      if (m.facts.size() < 2) continue;
      m.has_none_value = !(g.exactly_one && m.facts.size() == g.facts.size());
      m.name = g.name;
      covered.insert(m.facts.begin(), m.facts.end());
      out.push_back(std::move(m));
    }
    return out;
  }

  const LiftedTask& lifted_;
  const AtomTable& table_;
  const GroundTask& task_;
  std::vector<std::uint32_t> fact_instance_;
  std::vector<std::vector<FactId>> facts_of_;
  std::vector<std::vector<std::uint32_t>> ops_of_;
  std::vector<bool> initial_;
  struct ListInfo {
    std::vector<std::uint32_t> instances;  // of the list's maps, sorted
    bool mixed = false;                    // a map leaves its instance, or two maps share one
  };
  std::unordered_map<std::uint32_t, std::vector<PredicateId>> list_predicates_;  // by the list's first index
  std::vector<std::uint32_t> map_instance_;                                      // by fact map, per candidate
  std::unordered_map<std::uint32_t, ListInfo> list_info_;                        // by the list's first index
  std::vector<AddEvent> events_;
  std::vector<std::pair<std::uint32_t, std::int64_t>> deletes_;
};

}  // namespace

std::vector<MutexGroup> find_mutex_groups(const LiftedTask& lifted, const AtomTable& table, const GroundTask& task,
                                          MutexStatistics* statistics) {
  return InvariantFinder(lifted, table, task).run(statistics);
}

}  // namespace artiplan::task::detail
