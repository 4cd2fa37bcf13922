#include "search/landmarks/landmark_graph.hpp"

#include <algorithm>
#include <deque>
#include <limits>
#include <string_view>
#include <tuple>
#include <unordered_map>

namespace artiplan::search::landmarks {

namespace {

/// The delete relaxation as effect operators: an operator (or an axiom) is enabled when its precondition facts
/// are reached; each of its effects (its unconditional adds, each conditional effect) fires when the operator is
/// enabled and the effect's condition facts are reached. Negative conditions are dropped (true), which only
/// makes more reachable, so what is found unreachable really is.
class EffectRelaxation {
 public:
  explicit EffectRelaxation(const task::Task& task) : task_(task), num_ops_(task.num_operators()) {
    const std::size_t num_facts = task.num_facts();
    const std::size_t num_units = num_ops_ + task.num_axioms();
    unit_pre_begin_.push_back(0);
    unit_effect_begin_.push_back(0);
    eff_cond_begin_.push_back(0);
    eff_add_begin_.push_back(0);
    auto add_effect = [&](std::uint32_t unit, std::uint32_t task_effect, std::span<const task::Literal> condition,
                          std::span<const task::FactId> adds) {
      if (adds.empty()) return;
      eff_unit_.push_back(unit);
      eff_task_effect_.push_back(task_effect);
      for (const task::Literal& l : condition)
        if (l.positive) eff_cond_.push_back(l.fact);
      eff_cond_begin_.push_back(static_cast<std::uint32_t>(eff_cond_.size()));
      eff_add_.insert(eff_add_.end(), adds.begin(), adds.end());
      eff_add_begin_.push_back(static_cast<std::uint32_t>(eff_add_.size()));
    };
    for (std::uint32_t u = 0; u < num_units; ++u) {
      if (u < num_ops_) {
        const task::OperatorView op = task.op(u);
        for (const task::Literal& l : op.precondition)
          if (l.positive) unit_pre_.push_back(l.fact);
        add_effect(u, Achiever::no_effect, {}, op.add);
        for (std::uint32_t i = 0; i < op.num_effects; ++i) {
          const task::ConditionalEffectView e = task.effect(op.first_effect + i);
          add_effect(u, op.first_effect + i, e.condition, e.add);
        }
      } else {
        const task::AxiomView axiom = task.axiom(static_cast<task::AxiomId>(u - num_ops_));
        for (const task::Literal& l : axiom.body)
          if (l.positive) unit_pre_.push_back(l.fact);
        const task::FactId head = axiom.head;
        add_effect(u, Achiever::no_effect, {}, std::span<const task::FactId>(&head, 1));
      }
      unit_pre_begin_.push_back(static_cast<std::uint32_t>(unit_pre_.size()));
      unit_effect_begin_.push_back(static_cast<std::uint32_t>(eff_unit_.size()));
    }
    // Indexes: fact -> units needing it, effects needing it, effects adding it.
    auto build = [&](std::size_t items, auto range_of, std::vector<std::uint32_t>& begin,
                     std::vector<std::uint32_t>& index) {
      begin.assign(num_facts + 1, 0);
      for (std::uint32_t i = 0; i < items; ++i)
        for (task::FactId f : range_of(i)) ++begin[f + 1];
      for (std::size_t f = 0; f < num_facts; ++f) begin[f + 1] += begin[f];
      index.resize(begin.back());
      std::vector<std::uint32_t> fill(begin.begin(), begin.end() - 1);
      for (std::uint32_t i = 0; i < items; ++i)
        for (task::FactId f : range_of(i)) index[fill[f]++] = i;
    };
    build(
        num_units, [&](std::uint32_t u) { return unit_pre(u); }, fact_units_begin_, fact_units_);
    build(
        eff_unit_.size(), [&](std::uint32_t e) { return eff_cond(e); }, fact_conds_begin_, fact_conds_);
    build(
        eff_unit_.size(), [&](std::uint32_t e) { return eff_add(e); }, fact_adders_begin_, fact_adders_);
    reached_.resize(num_facts);
    unit_left_.resize(num_units);
    eff_left_.resize(eff_unit_.size());
  }

  [[nodiscard]] std::span<const task::FactId> unit_pre(std::uint32_t u) const {
    return {unit_pre_.data() + unit_pre_begin_[u], unit_pre_begin_[u + 1] - unit_pre_begin_[u]};
  }
  [[nodiscard]] std::span<const task::FactId> eff_cond(std::uint32_t e) const {
    return {eff_cond_.data() + eff_cond_begin_[e], eff_cond_begin_[e + 1] - eff_cond_begin_[e]};
  }
  [[nodiscard]] std::span<const task::FactId> eff_add(std::uint32_t e) const {
    return {eff_add_.data() + eff_add_begin_[e], eff_add_begin_[e + 1] - eff_add_begin_[e]};
  }
  [[nodiscard]] std::span<const std::uint32_t> adders(task::FactId f) const {
    return {fact_adders_.data() + fact_adders_begin_[f], fact_adders_begin_[f + 1] - fact_adders_begin_[f]};
  }
  [[nodiscard]] std::uint32_t unit_of(std::uint32_t e) const { return eff_unit_[e]; }
  [[nodiscard]] bool is_operator(std::uint32_t unit) const { return unit < num_ops_; }
  [[nodiscard]] std::uint32_t task_effect(std::uint32_t e) const { return eff_task_effect_[e]; }

  /// Relaxed reachability from the initial state without the effects that add a fact of `excluded`.
  /// Afterwards reached(f) and enabled(e) (every precondition and condition of effect e reached) can be asked.
  void explore(std::span<const task::FactId> excluded) {
    std::fill(reached_.begin(), reached_.end(), 0);
    for (std::uint32_t u = 0; u < unit_left_.size(); ++u) unit_left_[u] = unit_pre_begin_[u + 1] - unit_pre_begin_[u];
    for (std::uint32_t e = 0; e < eff_left_.size(); ++e) eff_left_[e] = eff_cond_begin_[e + 1] - eff_cond_begin_[e] + 1;
    queue_.clear();
    for (task::FactId f : task_.initial_facts()) reach(f);
    for (std::uint32_t u = 0; u < unit_left_.size(); ++u)
      if (unit_left_[u] == 0) enable_unit(u, excluded);
    while (!queue_.empty()) {
      const task::FactId f = queue_.front();
      queue_.pop_front();
      for (std::uint32_t i = fact_units_begin_[f]; i < fact_units_begin_[f + 1]; ++i)
        if (--unit_left_[fact_units_[i]] == 0) enable_unit(fact_units_[i], excluded);
      for (std::uint32_t i = fact_conds_begin_[f]; i < fact_conds_begin_[f + 1]; ++i)
        if (--eff_left_[fact_conds_[i]] == 0) fire(fact_conds_[i], excluded);
    }
  }
  [[nodiscard]] bool reached(task::FactId f) const { return reached_[f] != 0; }
  [[nodiscard]] bool enabled(std::uint32_t e) const { return eff_left_[e] == 0; }

 private:
  void reach(task::FactId f) {
    if (reached_[f]) return;
    reached_[f] = 1;
    queue_.push_back(f);
  }
  void enable_unit(std::uint32_t u, std::span<const task::FactId> excluded) {
    for (std::uint32_t e = unit_effect_begin_[u]; e < unit_effect_begin_[u + 1]; ++e)
      if (--eff_left_[e] == 0) fire(e, excluded);
  }
  void fire(std::uint32_t e, std::span<const task::FactId> excluded) {
    const auto adds = eff_add(e);
    for (task::FactId x : excluded)
      if (std::find(adds.begin(), adds.end(), x) != adds.end()) return;
    for (task::FactId f : adds) reach(f);
  }

  const task::Task& task_;
  std::size_t num_ops_;
  std::vector<std::uint32_t> unit_pre_begin_, unit_pre_, unit_effect_begin_;
  std::vector<std::uint32_t> eff_unit_, eff_task_effect_, eff_cond_begin_, eff_cond_, eff_add_begin_, eff_add_;
  std::vector<std::uint32_t> fact_units_begin_, fact_units_, fact_conds_begin_, fact_conds_, fact_adders_begin_,
      fact_adders_;
  std::vector<std::uint8_t> reached_;
  std::vector<std::uint32_t> unit_left_, eff_left_;
  std::deque<task::FactId> queue_;
};

/// Whether making `a` true destroys `b`: both are values of one variable, or every achiever of `a` deletes `b`
/// (or gives b's variable another value).
bool interferes(const task::Task& task, const Landmark& a, task::FactId b) {
  const task::FactInfo& fa = task.fact(a.fact);
  const task::FactInfo& fb = task.fact(b);
  if (fa.variable == fb.variable) return a.fact != b;
  if (a.achievers.empty()) return false;
  auto destroys = [&](std::span<const task::FactId> adds, std::span<const task::FactId> dels) {
    if (std::find(dels.begin(), dels.end(), b) != dels.end()) return true;
    return std::any_of(adds.begin(), adds.end(),
                       [&](task::FactId f) { return f != b && task.fact(f).variable == fb.variable; });
  };
  for (const Achiever& achiever : a.achievers) {
    const task::OperatorView op = task.op(achiever.op);
    bool destroyed = destroys(op.add, op.del);
    if (!destroyed && achiever.effect != Achiever::no_effect) {
      const task::ConditionalEffectView e = task.effect(achiever.effect);
      destroyed = destroys(e.add, e.del);
    }
    if (!destroyed) return false;
  }
  return true;
}

}  // namespace

LandmarkGraph::LandmarkGraph(const task::Task& task, bool unit_costs, const std::function<bool()>& stop)
    : of_fact_(task.num_facts(), no_landmark) {
  EffectRelaxation relaxation(task);
  std::vector<std::uint8_t> initially(task.num_facts(), 0);
  for (task::FactId f : task.initial_facts()) initially[f] = 1;
  std::vector<std::uint32_t> in_disjunction(task.num_facts(), no_landmark);  // per fact
  std::vector<std::uint8_t> dropped;  // per landmark: a disjunction one of whose facts is a simple landmark
  auto add_landmark = [&](task::FactId f) {
    if (of_fact_[f] != no_landmark) return of_fact_[f];
    if (in_disjunction[f] != no_landmark) dropped[in_disjunction[f]] = 1;  // the simple landmark implies it
    Landmark l;
    l.fact = f;
    l.facts = {f};
    l.initially_true = initially[f] != 0;
    of_fact_[f] = static_cast<std::uint32_t>(landmarks_.size());
    landmarks_.push_back(std::move(l));
    dropped.push_back(0);
    return of_fact_[f];
  };
  // The disjunctive landmark of `facts` (increasing), or no_landmark when one of them holds initially (the
  // disjunction says nothing), is a simple landmark (which says more) or belongs to another disjunction.
  auto add_disjunctive = [&](std::vector<task::FactId> facts) {
    std::uint32_t existing = no_landmark;
    for (task::FactId f : facts) {
      if (initially[f] != 0 || of_fact_[f] != no_landmark) return no_landmark;
      if (in_disjunction[f] == no_landmark) continue;
      if (existing != no_landmark && existing != in_disjunction[f]) return no_landmark;
      existing = in_disjunction[f];
    }
    if (existing != no_landmark)
      return landmarks_[existing].facts == facts && dropped[existing] == 0 ? existing : no_landmark;
    const auto id = static_cast<std::uint32_t>(landmarks_.size());
    for (task::FactId f : facts) in_disjunction[f] = id;
    Landmark l;
    l.fact = facts.front();
    l.facts = std::move(facts);
    landmarks_.push_back(std::move(l));
    dropped.push_back(0);
    return id;
  };
  // Disjunctions are drawn from the facts of one predicate (not derived ones, nor facts made in code).
  std::vector<std::uint32_t> fact_class(task.num_facts(), no_landmark);
  std::uint32_t num_classes = 0;
  {
    std::unordered_map<std::string_view, std::uint32_t> ids;
    for (task::FactId f = 0; f < task.num_facts(); ++f) {
      const std::string_view predicate = task.atom(f).predicate;
      if (task.fact(f).derived || predicate.empty()) continue;
      fact_class[f] = ids.try_emplace(predicate, static_cast<std::uint32_t>(ids.size())).first->second;
    }
    num_classes = static_cast<std::uint32_t>(ids.size());
  }
  // The relaxation from the initial state decides which facts exist at all; derived facts true initially come
  // from the axioms, so they count as initially true only when reached by axioms alone (not decided here).
  relaxation.explore({});
  for (const task::Literal& g : task.goal()) {
    if (!g.positive) continue;
    const std::uint32_t id = add_landmark(g.fact);
    landmarks_[id].goal = true;
    if (!relaxation.reached(g.fact)) unreachable_ = true;
  }
  std::vector<std::uint32_t> shared_count(task.num_facts(), 0);
  std::vector<std::uint32_t> stamp(task.num_facts(), 0);
  std::vector<task::FactId> touched;
  std::vector<std::uint32_t> class_count(num_classes, 0), class_stamp(num_classes, 0), touched_classes;
  std::vector<std::pair<std::uint32_t, task::FactId>> class_facts;  // (class, precondition) of the achievers
  std::vector<std::uint32_t> achievers;
  // The effects adding one of `facts`, each once (only those enabled in the last exploration, if asked).
  auto collect_adders = [&](std::span<const task::FactId> facts, bool enabled_only) {
    achievers.clear();
    for (task::FactId f : facts)
      for (std::uint32_t e : relaxation.adders(f))
        if (!enabled_only || relaxation.enabled(e)) achievers.push_back(e);
    std::sort(achievers.begin(), achievers.end());
    achievers.erase(std::unique(achievers.begin(), achievers.end()), achievers.end());
  };
  // Back-chaining: every landmark not initially true gets the shared preconditions of its possible first
  // achievers as new landmarks, ordered greedy-necessarily before it; and, for each predicate of which every
  // first achiever needs a fact, the set of those facts as a disjunctive landmark (2 to 4 facts).
  for (std::uint32_t next = 0; next < landmarks_.size() && !unreachable_; ++next) {
    if (stop && stop()) {
      truncated_ = true;
      break;
    }
    if (landmarks_[next].initially_true || dropped[next] != 0) continue;
    const std::vector<task::FactId> facts = landmarks_[next].facts;  // a copy: landmarks_ grows below
    relaxation.explore(facts);
    collect_adders(facts, true);
    const auto first_achievers = static_cast<std::uint32_t>(achievers.size());
    if (first_achievers == 0) {
      unreachable_ = true;
      break;
    }
    touched.clear();
    touched_classes.clear();
    class_facts.clear();
    for (std::uint32_t k = 0; k < first_achievers; ++k) {
      const std::uint32_t e = achievers[k];
      auto count = [&](task::FactId f) {
        if (stamp[f] == k + 1) return;  // listed twice in one achiever
        stamp[f] = k + 1;
        if (shared_count[f]++ == 0) touched.push_back(f);
        const std::uint32_t c = fact_class[f];
        if (c == no_landmark) return;
        class_facts.emplace_back(c, f);
        if (class_stamp[c] == k + 1) return;
        class_stamp[c] = k + 1;
        if (class_count[c]++ == 0) touched_classes.push_back(c);
      };
      for (task::FactId f : relaxation.unit_pre(relaxation.unit_of(e))) count(f);
      for (task::FactId f : relaxation.eff_cond(e)) count(f);
    }
    std::vector<std::uint32_t> parents;
    for (task::FactId f : touched) {
      if (shared_count[f] == first_achievers && std::find(facts.begin(), facts.end(), f) == facts.end())
        parents.push_back(f);
      shared_count[f] = 0;
      stamp[f] = 0;
    }
    std::sort(parents.begin(), parents.end());
    for (task::FactId f : parents) {
      const std::uint32_t p = add_landmark(f);
      orderings_.push_back({p, next, OrderingKind::greedy_necessary});
    }
    std::sort(class_facts.begin(), class_facts.end());
    class_facts.erase(std::unique(class_facts.begin(), class_facts.end()), class_facts.end());
    std::sort(touched_classes.begin(), touched_classes.end());
    for (std::uint32_t c : touched_classes) {
      if (class_count[c] == first_achievers) {
        const auto begin = std::lower_bound(class_facts.begin(), class_facts.end(), std::make_pair(c, 0U));
        auto end = begin;
        while (end != class_facts.end() && end->first == c) ++end;
        const auto size = static_cast<std::size_t>(end - begin);
        if (size >= 2 && size <= 4) {
          std::vector<task::FactId> disjunction;
          for (auto it = begin; it != end; ++it) disjunction.push_back(it->second);
          const std::uint32_t d = add_disjunctive(std::move(disjunction));
          if (d != no_landmark && d != next) orderings_.push_back({d, next, OrderingKind::greedy_necessary});
        }
      }
      class_count[c] = 0;
      class_stamp[c] = 0;
    }
  }
  // Disjunctions that a simple landmark found later implies are left out.
  if (std::find(dropped.begin(), dropped.end(), 1) != dropped.end()) {
    std::vector<std::uint32_t> index(landmarks_.size(), no_landmark);
    std::uint32_t kept = 0;
    for (std::uint32_t i = 0; i < landmarks_.size(); ++i) {
      if (dropped[i] != 0) continue;
      index[i] = kept;
      if (kept != i) landmarks_[kept] = std::move(landmarks_[i]);
      ++kept;
    }
    landmarks_.resize(kept);
    std::erase_if(orderings_,
                  [&](const Ordering& o) { return index[o.from] == no_landmark || index[o.to] == no_landmark; });
    for (Ordering& o : orderings_) {
      o.from = index[o.from];
      o.to = index[o.to];
    }
    for (std::uint32_t& l : of_fact_)
      if (l != no_landmark) l = index[l];
  }
  // Achievers (operators only) and cheapest cost of each landmark.
  for (Landmark& l : landmarks_) {
    l.min_cost = std::numeric_limits<std::int64_t>::max();
    collect_adders(l.facts, false);
    for (std::uint32_t e : achievers) {
      const std::uint32_t unit = relaxation.unit_of(e);
      if (!relaxation.is_operator(unit)) {
        l.min_cost = 0;  // derived by an axiom
        continue;
      }
      l.achievers.push_back({unit, relaxation.task_effect(e)});
      l.min_cost = std::min<std::int64_t>(l.min_cost, unit_costs ? 1 : std::max<std::int64_t>(0, task.op(unit).cost));
    }
    if (l.min_cost == std::numeric_limits<std::int64_t>::max()) l.min_cost = 0;
  }
  // Natural orderings: B cannot be reached in the relaxation before A.
  if (!truncated_ && !unreachable_) {
    for (std::uint32_t a = 0; a < landmarks_.size(); ++a) {
      if (stop && stop()) {
        truncated_ = true;
        break;
      }
      if (landmarks_[a].initially_true) continue;
      relaxation.explore(landmarks_[a].facts);
      for (std::uint32_t b = 0; b < landmarks_.size(); ++b) {
        // Into simple landmarks only, as in Fast Downward: a disjunction that must wait for its predecessors
        // before it counts as accepted misled lama (depot p09: 280 192 expansions instead of 8 882).
        if (b == a || landmarks_[b].initially_true || landmarks_[b].disjunctive()) continue;
        if (!relaxation.reached(landmarks_[b].fact)) orderings_.push_back({a, b, OrderingKind::natural});
      }
    }
  }
  auto index_orderings = [&] {
    for (Landmark& l : landmarks_) {
      l.parents.clear();
      l.children.clear();
    }
    for (std::uint32_t i = 0; i < orderings_.size(); ++i) {
      landmarks_[orderings_[i].to].parents.push_back(i);
      landmarks_[orderings_[i].from].children.push_back(i);
    }
  };
  // Duplicates: keep the strongest kind per pair.
  std::sort(orderings_.begin(), orderings_.end(), [](const Ordering& x, const Ordering& y) {
    return std::tie(x.from, x.to, x.kind) < std::tie(y.from, y.to, y.kind);
  });
  orderings_.erase(std::unique(orderings_.begin(), orderings_.end(),
                               [](const Ordering& x, const Ordering& y) { return x.from == y.from && x.to == y.to; }),
                   orderings_.end());
  index_orderings();
  // Reasonable orderings, approximated as in Hoffmann, Porteous and Sebastia (2004): A before B when achieving
  // A destroys B and B must hold at the end (a goal) or together with A below a common later landmark. Between
  // simple landmarks only, as in Fast Downward.
  std::vector<Ordering> reasonable;
  for (std::uint32_t b = 0; b < landmarks_.size(); ++b) {
    if (landmarks_[b].disjunctive()) continue;
    std::vector<std::uint32_t> candidates;
    if (landmarks_[b].goal) {
      for (std::uint32_t a = 0; a < landmarks_.size(); ++a) candidates.push_back(a);
    } else {
      for (std::uint32_t out : landmarks_[b].children)
        for (std::uint32_t in : landmarks_[orderings_[out].to].parents) candidates.push_back(orderings_[in].from);
      std::sort(candidates.begin(), candidates.end());
      candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    }
    for (std::uint32_t a : candidates) {
      if (a == b || landmarks_[a].initially_true || landmarks_[a].disjunctive()) continue;
      if (has_ordering(a, b, OrderingKind::greedy_necessary) || has_ordering(a, b, OrderingKind::natural)) continue;
      if (interferes(task, landmarks_[a], landmarks_[b].fact)) reasonable.push_back({a, b, OrderingKind::reasonable});
    }
  }
  orderings_.insert(orderings_.end(), reasonable.begin(), reasonable.end());
  // Break cycles, weakest kinds first: an ordering inside a strongly connected component is dropped.
  for (OrderingKind weakest : {OrderingKind::reasonable, OrderingKind::natural, OrderingKind::greedy_necessary}) {
    index_orderings();
    const std::size_t n = landmarks_.size();
    std::vector<std::uint32_t> component(n, no_landmark), low(n), order(n, no_landmark);
    std::vector<std::uint32_t> stack, call;
    std::vector<std::uint32_t> edge_pos(n, 0);
    std::uint32_t counter = 0, components = 0;
    std::vector<std::uint8_t> on_stack(n, 0);
    for (std::uint32_t root = 0; root < n; ++root) {  // Tarjan, iterative
      if (order[root] != no_landmark) continue;
      call.push_back(root);
      order[root] = low[root] = counter++;
      stack.push_back(root);
      on_stack[root] = 1;
      while (!call.empty()) {
        const std::uint32_t v = call.back();
        if (edge_pos[v] < landmarks_[v].children.size()) {
          const std::uint32_t w = orderings_[landmarks_[v].children[edge_pos[v]++]].to;
          if (order[w] == no_landmark) {
            order[w] = low[w] = counter++;
            stack.push_back(w);
            on_stack[w] = 1;
            call.push_back(w);
          } else if (on_stack[w]) {
            low[v] = std::min(low[v], order[w]);
          }
          continue;
        }
        call.pop_back();
        if (!call.empty()) low[call.back()] = std::min(low[call.back()], low[v]);
        if (low[v] == order[v]) {
          std::uint32_t w = 0;
          do {
            w = stack.back();
            stack.pop_back();
            on_stack[w] = 0;
            component[w] = components;
          } while (w != v);
          ++components;
        }
      }
    }
    std::erase_if(orderings_,
                  [&](const Ordering& o) { return o.kind == weakest && component[o.from] == component[o.to]; });
  }
  index_orderings();
}

bool LandmarkGraph::has_ordering(std::uint32_t from, std::uint32_t to, OrderingKind kind) const {
  for (std::uint32_t i : landmarks_[to].parents)
    if (orderings_[i].from == from && orderings_[i].kind == kind) return true;
  return false;
}

std::size_t LandmarkGraph::memory_bytes() const {
  std::size_t bytes = orderings_.capacity() * sizeof(Ordering) + of_fact_.capacity() * 4;
  for (const Landmark& l : landmarks_)
    bytes += sizeof(Landmark) + l.facts.capacity() * 4 + l.achievers.capacity() * sizeof(Achiever) +
             (l.parents.capacity() + l.children.capacity()) * 4;
  return bytes;
}

}  // namespace artiplan::search::landmarks
