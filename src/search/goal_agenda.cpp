#include "search/goal_agenda.hpp"

#include <algorithm>
#include <functional>
#include <limits>

#include "search/best_first.hpp"
#include "search/engines.hpp"
#include "search/evaluators.hpp"
#include "search/plan_neighbourhood.hpp"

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

std::vector<std::vector<Condition>> reasonable_agenda(const CompiledTask& t, std::uint64_t work_budget) {
  std::vector<Assignment> goals;
  std::vector<Condition> others;  // inequalities: kept for the last stage
  for (const Condition& c : t.goal) {
    if (c.equal)
      goals.push_back({c.var, c.value});
    else
      others.push_back(c);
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

}  // namespace

MovedVariables moved_variables(const CompiledTask& t) {
  MovedVariables moved;
  moved.begin.reserve(t.operators.size() + 1);
  std::vector<std::uint32_t> vars;
  for (const CompiledOperator& op : t.operators) {
    moved.begin.push_back(static_cast<std::uint32_t>(moved.vars.size()));
    vars.clear();
    for (const Assignment& x : t.atom_span(op.add)) {
      bool already = false;  // an add the precondition already makes true changes nothing
      for (const Condition& c : t.span(op.precondition))
        already = already || (c.equal && c.var == x.var && c.value == x.value);
      if (!already) vars.push_back(x.var);
    }
    for (const Assignment& d : t.atom_span(op.del)) vars.push_back(d.var);
    for (std::uint32_t s = op.shifts.begin; s < op.shifts.end; ++s) vars.push_back(t.shifts[s].var);
    for (std::uint32_t e = op.effects.begin; e < op.effects.end; ++e) {
      for (const Assignment& x : t.atom_span(t.effects[e].add)) vars.push_back(x.var);
      for (const Assignment& d : t.atom_span(t.effects[e].del)) vars.push_back(d.var);
    }
    std::sort(vars.begin(), vars.end());
    vars.erase(std::unique(vars.begin(), vars.end()), vars.end());
    moved.vars.insert(moved.vars.end(), vars.begin(), vars.end());
  }
  moved.begin.push_back(static_cast<std::uint32_t>(moved.vars.size()));
  return moved;
}

namespace {

std::vector<std::vector<Condition>> non_disturbing(const CompiledTask& t, const MovedVariables& moved,
                                                   std::uint64_t work_budget) {
  std::vector<std::vector<Condition>> single{t.goal};
  std::vector<Assignment> goals;
  std::vector<Condition> others;
  std::vector<std::int64_t> goal_of_var(t.domain_size.size(), -1);
  for (const Condition& c : t.goal) {
    if (!c.equal) {
      others.push_back(c);
      continue;
    }
    if (goal_of_var[c.var] >= 0) return single;  // two values asked of one variable: leave it to the search
    goal_of_var[c.var] = static_cast<std::int64_t>(goals.size());
    goals.push_back({c.var, c.value});
  }
  const std::size_t n = goals.size();
  if (n < 2) return single;
  // Per operator, how many goal variables it moves that are not placed yet; per goal, the operators moving it.
  const std::size_t num_ops = t.operators.size();
  std::vector<std::uint32_t> unplaced(num_ops, 0);
  std::vector<std::vector<std::uint32_t>> movers(n);
  std::uint64_t work = 0;
  for (std::uint32_t o = 0; o < num_ops; ++o) {
    if (!t.operators[o].satisfiable) continue;
    for (std::uint32_t i = moved.begin[o]; i < moved.begin[o + 1]; ++i) {
      const std::int64_t g = goal_of_var[moved.vars[i]];
      if (g < 0) continue;
      ++unplaced[o];
      movers[g].push_back(o);
    }
    work += moved.begin[o + 1] - moved.begin[o] + 1;
    if (work > work_budget) return single;
  }
  std::vector<bool> placed(n, false), queued(n, false);
  std::vector<std::uint32_t> layer;
  // An operator that moves exactly one unplaced goal, and can achieve it, makes that goal placeable.
  auto consider = [&](std::uint32_t o) {
    std::int64_t only = -1;
    for (std::uint32_t i = moved.begin[o]; i < moved.begin[o + 1] && only < 0; ++i) {
      const std::int64_t g = goal_of_var[moved.vars[i]];
      if (g >= 0 && !placed[g]) only = g;
    }
    work += moved.begin[o + 1] - moved.begin[o];
    if (only >= 0 && !queued[only] && achieves(t, t.operators[o], goals[only])) {
      queued[only] = true;
      layer.push_back(static_cast<std::uint32_t>(only));
    }
  };
  for (std::uint32_t o = 0; o < num_ops; ++o)
    if (t.operators[o].satisfiable && unplaced[o] == 1) consider(o);
  std::vector<std::vector<Condition>> backwards;  // the last stage first
  std::size_t num_placed = 0;
  while (!layer.empty()) {
    std::sort(layer.begin(), layer.end());
    std::vector<Condition> stage;
    for (std::uint32_t g : layer) {
      placed[g] = true;
      stage.push_back({goals[g].var, goals[g].value, true});
    }
    num_placed += layer.size();
    backwards.push_back(std::move(stage));
    const std::vector<std::uint32_t> done = std::move(layer);
    layer.clear();
    for (std::uint32_t g : done)
      for (std::uint32_t o : movers[g])
        if (--unplaced[o] == 1) consider(o);
    if (work > work_budget) return single;
  }
  if (backwards.size() + (num_placed < n ? 1 : 0) < 2) return single;
  std::vector<std::vector<Condition>> stages;
  if (num_placed < n) {  // goals no operator reaches without disturbing others: first, together
    stages.emplace_back();
    for (std::size_t g = 0; g < n; ++g)
      if (!placed[g]) stages.back().push_back({goals[g].var, goals[g].value, true});
  }
  stages.insert(stages.end(), std::make_move_iterator(backwards.rbegin()), std::make_move_iterator(backwards.rend()));
  stages.back().insert(stages.back().end(), others.begin(), others.end());
  return stages;
}

}  // namespace

std::vector<std::vector<Condition>> non_disturbing_agenda(const CompiledTask& task, std::uint64_t work_budget) {
  return non_disturbing(task, moved_variables(task), work_budget);
}

std::vector<std::vector<Condition>> goal_agenda(const CompiledTask& task, std::uint64_t work_budget) {
  std::vector<std::vector<Condition>> non_disturbing = non_disturbing_agenda(task, work_budget);
  // One goal per stage cannot be split further: the (costlier) reasonable orderings are not needed.
  std::size_t equalities = 0;
  for (const Condition& c : task.goal) equalities += c.equal ? 1 : 0;
  if (non_disturbing.size() >= equalities) return non_disturbing;
  std::vector<std::vector<Condition>> reasonable = reasonable_agenda(task, work_budget);
  return non_disturbing.size() > reasonable.size() ? non_disturbing : reasonable;
}

// ---- the staged search ------------------------------------------------------------------------------------

namespace {

/// Breadth-first search from a start state to a goal test, over all applicable operators or over a given few;
/// one registry for all the stages (a state seen in an earlier stage is a new node in this one).
class StageSearch final : public SearchBase {
 public:
  using SearchBase::SearchBase;
  enum class Result { solved, exhausted, over_budget, limit };

  Result run(const Word* start, const std::vector<std::uint32_t>* only, const std::vector<Condition>& goal,
             std::size_t max_states, std::vector<std::uint32_t>& plan, std::vector<Word>& reached) {
    ++round_;
    limit_.reset();
    const StateId root = add_root(start);
    if (root == no_state) return Result::exhausted;
    mark(root);
    auto is_goal = [&](StateId s) {
      const Word* w = registry_.get(s);
      for (const Condition& c : goal)
        if (!task_.satisfied(w, c)) return false;
      return true;
    };
    auto finish = [&](StateId s) {
      plan = extract_plan(s);
      const Word* w = registry_.get(s);
      reached.assign(w, w + registry_.words());
      return Result::solved;
    };
    if (is_goal(root)) return finish(root);
    std::vector<StateId> queue{root};
    std::size_t head = 0;
    while (head < queue.size()) {
      if (auto limit =
              guard_.check([&] { return base_memory_bytes() + queue.capacity() * 4 + seen_.capacity() * 4; })) {
        limit_ = limit;
        return Result::limit;
      }
      const StateId state = queue[head++];
      ++stats_.expanded;
      if (only == nullptr) {
        generator_.applicable(registry_.get(state), applicable_);
      } else {
        applicable_.clear();
        const Word* w = registry_.get(state);
        for (std::uint32_t op : *only)
          if (task_.satisfied(w, task_.operators[op].precondition)) applicable_.push_back(op);
      }
      for (std::uint32_t op : applicable_) {
        bool is_new = false;
        const StateId next = generate(state, op, is_new);
        if (next == no_state || (!is_new && next < seen_.size() && seen_[next] == round_)) continue;
        mark(next);
        set_node(next, state, op, g_[state] + op_cost(op));
        if (is_goal(next)) return finish(next);
        if (queue.size() > max_states) return Result::over_budget;
        queue.push_back(next);
      }
    }
    return Result::exhausted;
  }
  [[nodiscard]] std::optional<Status> limit() const { return limit_; }
  [[nodiscard]] std::size_t state_bytes() const { return registry_.words() * sizeof(Word); }

 private:
  void mark(StateId s) {
    if (s >= seen_.size()) seen_.resize(std::max<std::size_t>(2 * seen_.size(), s + 1), 0);
    seen_[s] = round_;
  }
  std::vector<std::uint32_t> seen_;  // per state: the round that last reached it
  std::uint32_t round_ = 0;
  std::optional<Status> limit_;
};

/// The operators that can matter to reaching `goal` without moving a goal of an earlier stage: backwards from
/// the goal's variables, the operators that move a relevant variable (and are allowed), and the variables their
/// preconditions read or the conditions of their effects on relevant variables read. Empty when the analysis
/// goes over its budget (then every operator is used).
class Relevance {
 public:
  Relevance(const CompiledTask& t, const MovedVariables& moved)
      : t_(t), var_round_(t.domain_size.size(), 0), op_round_(t.operators.size(), 0) {
    std::vector<std::uint32_t> count(t.domain_size.size() + 1, 0);
    for (std::uint32_t v : moved.vars) ++count[v + 1];
    for (std::size_t v = 1; v < count.size(); ++v) count[v] += count[v - 1];
    movers_begin_ = count;
    movers_.resize(moved.vars.size());
    for (std::uint32_t o = 0; o + 1 < moved.begin.size(); ++o)
      for (std::uint32_t i = moved.begin[o]; i < moved.begin[o + 1]; ++i) movers_[count[moved.vars[i]]++] = o;
  }

  /// `allowed(o)` says whether operator o may be used in this stage.
  template <typename Allowed>
  bool operators_for(const std::vector<Condition>& goal, const Allowed& allowed, std::vector<std::uint32_t>& out,
                     std::uint64_t budget) {
    ++round_;
    out.clear();
    std::vector<std::uint32_t> work_list;
    auto relevant = [&](std::uint32_t v) {
      if (var_round_[v] == round_) return;
      var_round_[v] = round_;
      work_list.push_back(v);
    };
    for (const Condition& c : goal) relevant(c.var);
    std::uint64_t work = 0;
    while (!work_list.empty()) {
      const std::uint32_t v = work_list.back();
      work_list.pop_back();
      for (std::uint32_t i = movers_begin_[v]; i < movers_begin_[v + 1]; ++i) {
        const std::uint32_t o = movers_[i];
        if (!t_.operators[o].satisfiable || !allowed(o)) continue;
        const CompiledOperator& op = t_.operators[o];
        if (op_round_[o] != round_) {
          op_round_[o] = round_;
          out.push_back(o);
          for (const Condition& c : t_.span(op.precondition)) relevant(c.var);
        }
        // The conditions that decide what the operator does to v (a shift reads v itself).
        for (std::uint32_t e = op.effects.begin; e < op.effects.end; ++e) {
          const CompiledEffect& effect = t_.effects[e];
          bool touches = false;
          for (const Assignment& x : t_.atom_span(effect.add)) touches = touches || x.var == v;
          for (const Assignment& d : t_.atom_span(effect.del)) touches = touches || d.var == v;
          if (touches)
            for (const Condition& c : t_.span(effect.condition)) relevant(c.var);
          work += effect.add.size() + effect.del.size() + 1;
        }
        work += op.precondition.size() + 1;
        if (work > budget) return false;
      }
    }
    std::sort(out.begin(), out.end());
    return true;
  }

 private:
  const CompiledTask& t_;
  std::vector<std::uint32_t> movers_begin_, movers_;
  std::vector<std::uint32_t> var_round_, op_round_;
  std::uint32_t round_ = 0;
};

Outcome best_first_agenda(const EngineInput& in, std::vector<std::vector<Condition>> stages) {
  AgendaEvaluator evaluator(in.task, std::move(stages), 1);
  BestFirstConfig config;
  config.goal_test_at_generation = true;
  BestFirstSearch search(in.task, in.generator, in.options, in.guard, evaluator, config);
  return search.run();
}

// A task whose whole state space is at most this many states is searched breadth-first in one go: optimal.
constexpr double small_state_space = 1 << 15;
// States of one stage's breadth-first search before it gives up (then: best-first over the agenda), and the
// memory they may take: a stage that needs more is not "cheap", and the best-first search should get the time.
constexpr std::size_t stage_memory_bytes = std::size_t{16} << 20;
constexpr std::size_t max_stage_states = 100'000;

/// The agenda's plan: its stages one after the other.
Outcome staged_plan(const EngineInput& in) {
  const CompiledTask& t = in.task;
  const std::vector<std::vector<Condition>>& stages = in.context.goal_agenda();
  const MovedVariables moved = moved_variables(t);
  std::vector<bool> is_moved(t.domain_size.size(), false);
  for (std::uint32_t v : moved.vars) is_moved[v] = true;
  double states = 1;
  for (std::uint32_t v = 0; v < t.domain_size.size() && states <= small_state_space; ++v)
    if (is_moved[v]) states *= t.domain_size[v];
  const bool whole = states <= small_state_space;
  std::vector<std::vector<Condition>> plan_stages = whole ? std::vector<std::vector<Condition>>{t.goal} : stages;

  // The stage of each goal variable, and per operator the earliest stage whose goal it moves.
  std::vector<std::uint32_t> stage_of_var(t.domain_size.size(), std::numeric_limits<std::uint32_t>::max());
  for (std::uint32_t s = 0; s < plan_stages.size(); ++s)
    for (const Condition& c : plan_stages[s]) stage_of_var[c.var] = std::min(stage_of_var[c.var], s);
  std::vector<std::uint32_t> first_moved(t.operators.size(), std::numeric_limits<std::uint32_t>::max());
  for (std::uint32_t o = 0; o < t.operators.size(); ++o)
    for (std::uint32_t i = moved.begin[o]; i < moved.begin[o + 1]; ++i)
      first_moved[o] = std::min(first_moved[o], stage_of_var[moved.vars[i]]);

  StageSearch search(t, in.generator, in.options, in.guard);
  Relevance relevance(t, moved);
  const std::size_t max_states =
      whole ? static_cast<std::size_t>(small_state_space) + 1
            : std::clamp<std::size_t>(stage_memory_bytes / std::max<std::size_t>(1, search.state_bytes()), 1000,
                                      max_stage_states);
  std::vector<Word> current(t.layout.words());
  Transition(t).initial_state(current.data());
  Outcome total;
  total.status = Status::solved;
  std::vector<Condition> goal_so_far;
  std::vector<std::uint32_t> ops, plan;
  std::vector<Word> reached;
  for (std::uint32_t s = 0; s < plan_stages.size(); ++s) {
    goal_so_far.insert(goal_so_far.end(), plan_stages[s].begin(), plan_stages[s].end());
    const bool restricted = !t.task.has_axioms() &&
                            relevance.operators_for(
                                plan_stages[s], [&](std::uint32_t o) { return first_moved[o] >= s; }, ops, 10'000'000);
    auto result = search.run(current.data(), restricted ? &ops : nullptr, goal_so_far, max_states, plan, reached);
    if (restricted && result != StageSearch::Result::solved && result != StageSearch::Result::limit)
      result = search.run(current.data(), nullptr, goal_so_far, max_states, plan, reached);
    if (result == StageSearch::Result::limit) {
      total.status = *search.limit();
      total.plan.clear();
      return total;
    }
    if (result != StageSearch::Result::solved) {
      in.guard.message("agenda: stage " + std::to_string(s + 1) + " of " + std::to_string(plan_stages.size()) +
                       " not solved breadth-first; best-first search over the agenda");
      return best_first_agenda(in, std::move(stages));
    }
    total.plan.insert(total.plan.end(), plan.begin(), plan.end());
    current.swap(reached);
  }
  total.cost = plan_cost(t, total.plan);
  return total;
}

// Work for the improvement of the agenda's plan: at most 10^6 successor computations (about 0.03 s of CPU on the
// articulated models), 3 steps only after a gain at 1 or 2; a task whose first round alone would need more keeps
// the agenda's plan.
constexpr ImprovementBudget agenda_improvement{1'000'000, 3, std::numeric_limits<double>::infinity(), 2};

}  // namespace

Outcome run_agenda(const EngineInput& in) {
  Outcome outcome = staged_plan(in);
  // In anytime mode the improvement comes after the first plan has been reported (run_anytime).
  if (outcome.status != Status::solved || in.options.anytime) return outcome;
  // A limit reached while improving leaves the plan found so far, which is valid.
  improve_plan(in, outcome.plan, outcome.cost, agenda_improvement);
  return outcome;
}

}  // namespace artiplan::search::detail
