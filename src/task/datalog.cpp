#include "task/datalog.hpp"

#include <algorithm>

#include "artiplan/task/grounder.hpp"

namespace artiplan::task::detail {

namespace {
constexpr std::uint64_t key_seed = 0x84222325cbf29ce4ULL;
constexpr std::uint64_t key_prime = 0x100000001b3ULL;

void filter_variables(const Filter& f, std::vector<std::uint32_t>& out) {
  auto add = [&out](Term t) {
    if (!is_constant(t)) out.push_back(static_cast<std::uint32_t>(t));
  };
  if (f.kind == Filter::Kind::absent) {
    for (Term t : f.atom.args) add(t);
  } else {
    add(f.a);
    add(f.b);
  }
}
}  // namespace

std::uint64_t Datalog::key_of(const Index& index, const std::uint32_t* args) {
  std::uint64_t key = key_seed;
  for (std::uint8_t pos : index.positions) key = (key ^ args[pos]) * key_prime;
  return key;
}

std::uint32_t Datalog::index_for(std::uint32_t predicate, const std::vector<std::uint8_t>& positions) {
  if (pred_indexes_.size() <= predicate) pred_indexes_.resize(predicate + 1);
  for (std::uint32_t i : pred_indexes_[predicate])
    if (indexes_[i].positions == positions) return i;
  const auto id = static_cast<std::uint32_t>(indexes_.size());
  Index index;
  index.predicate = predicate;
  index.positions = positions;
  for (std::uint32_t atom : atoms_of(predicate)) index.get(key_of(index, table_.args(atom))).push_back(atom);
  indexes_.push_back(std::move(index));
  pred_indexes_[predicate].push_back(id);
  return id;
}

void Datalog::insert_into_indexes(std::uint32_t atom) {
  const std::uint32_t predicate = table_.predicate(atom);
  if (known_.size() <= predicate) known_.resize(predicate + 1);
  known_[predicate].push_back(atom);
  if (predicate >= pred_indexes_.size()) return;
  const std::uint32_t* args = table_.args(atom);
  for (std::uint32_t i : pred_indexes_[predicate]) {
    Index& index = indexes_[i];
    index.get(key_of(index, args)).push_back(atom);
  }
}

bool Datalog::passes(const Filter& f, const std::uint32_t* binding) const {
  switch (f.kind) {
    case Filter::Kind::equal:
      return value(f.a, binding) == value(f.b, binding);
    case Filter::Kind::not_equal:
      return value(f.a, binding) != value(f.b, binding);
    case Filter::Kind::absent: {
      std::uint32_t args[16];
      std::vector<std::uint32_t> many;
      std::uint32_t* out = args;
      if (f.atom.args.size() > 16) {
        many.resize(f.atom.args.size());
        out = many.data();
      }
      for (std::size_t i = 0; i < f.atom.args.size(); ++i) out[i] = value(f.atom.args[i], binding);
      return table_.find(f.atom.predicate, out) == AtomTable::npos;
    }
  }
  return false;
}

JoinPlan Datalog::plan(const std::vector<RuleAtom>& body, const std::vector<Filter>& filters,
                       const std::vector<bool>& prebound, int trigger) {
  std::vector<bool> bound = prebound;
  auto is_bound = [&bound](Term t) {
    return is_constant(t) || (static_cast<std::size_t>(t) < bound.size() && bound[t]);
  };
  auto bind = [&bound](std::uint32_t v) {
    if (bound.size() <= v) bound.resize(v + 1, false);
    bound[v] = true;
  };
  std::vector<bool> filter_done(filters.size(), false);
  auto ready_filters = [&](std::vector<std::uint32_t>& out) {
    std::vector<std::uint32_t> vars;
    for (std::uint32_t f = 0; f < filters.size(); ++f) {
      if (filter_done[f]) continue;
      vars.clear();
      filter_variables(filters[f], vars);
      if (std::all_of(vars.begin(), vars.end(), [&](std::uint32_t v) { return is_bound(static_cast<Term>(v)); })) {
        filter_done[f] = true;
        out.push_back(f);
      }
    }
  };
  auto make_step = [&](std::uint32_t a) {
    JoinStep step;
    step.atom = a;
    std::vector<std::uint32_t> fresh;
    for (std::size_t pos = 0; pos < body[a].args.size(); ++pos) {
      const Term t = body[a].args[pos];
      const auto p = static_cast<std::uint8_t>(pos);
      if (is_bound(t)) {
        step.bound.emplace_back(p, t);
      } else if (std::find(fresh.begin(), fresh.end(), static_cast<std::uint32_t>(t)) == fresh.end()) {
        fresh.push_back(static_cast<std::uint32_t>(t));
        step.binds.emplace_back(p, static_cast<std::uint32_t>(t));
      } else {
        step.repeats.emplace_back(p, static_cast<std::uint32_t>(t));
      }
    }
    for (std::uint32_t v : fresh) bind(v);
    ready_filters(step.filters);
    return step;
  };

  JoinPlan plan;
  ready_filters(plan.initial_filters);
  std::vector<bool> done(body.size(), false);
  // A type atom over a bound variable is a membership test, not a join.
  auto take_members = [&](std::vector<std::pair<std::uint32_t, Term>>& out) {
    for (std::size_t a = 0; a < body.size(); ++a) {
      if (done[a] || static_cast<int>(a) == trigger || body[a].args.size() != 1) continue;
      const std::uint32_t p = body[a].predicate;
      if (p >= members_.size() || members_[p].empty() || !is_bound(body[a].args[0])) continue;
      done[a] = true;
      out.emplace_back(p, body[a].args[0]);
    }
  };
  take_members(plan.initial_members);
  if (trigger >= 0) {
    plan.has_trigger = true;
    done[trigger] = true;
    plan.trigger = make_step(static_cast<std::uint32_t>(trigger));
    take_members(plan.trigger.members);
  }
  for (;;) {
    int best = -1;
    long best_score = 0;
    for (std::size_t a = 0; a < body.size(); ++a) {
      if (done[a]) continue;
      long bound_count = 0;
      for (Term t : body[a].args) bound_count += is_bound(t) ? 1 : 0;
      const auto arity = static_cast<long>(body[a].args.size());
      const bool low = body[a].predicate < low_priority_.size() && low_priority_[body[a].predicate];
      long score = 0;
      if (bound_count == arity) {
        score = 1000000;  // a pure check: as early as possible
      } else {
        score = (low ? 0 : 10000) + bound_count * 100 - (arity - bound_count);
      }
      if (best < 0 || score > best_score) {
        best = static_cast<int>(a);
        best_score = score;
      }
    }
    if (best < 0) break;
    done[best] = true;
    JoinStep step = make_step(static_cast<std::uint32_t>(best));
    std::vector<std::uint8_t> positions;
    for (const auto& [pos, term] : step.bound) positions.push_back(pos);
    step.index = index_for(body[best].predicate, positions);
    take_members(step.members);
    plan.steps.push_back(std::move(step));
  }
  return plan;
}

std::uint32_t Datalog::add_rule(Rule rule) {
  const auto id = static_cast<std::uint32_t>(rules_.size());
  const std::vector<bool> none(rule.num_variables, false);
  for (std::size_t i = 0; i < rule.body.size(); ++i) {
    const std::uint32_t predicate = rule.body[i].predicate;
    if (triggers_.size() <= predicate) triggers_.resize(predicate + 1);
    triggers_[predicate].push_back(Trigger{id, plan(rule.body, rule.filters, none, static_cast<int>(i))});
  }
  rules_.push_back(std::move(rule));
  return id;
}

void Datalog::fire(const Rule& rule, const std::uint32_t* binding) {
  for (const RuleAtom& head : rule.heads) {
    head_args_.resize(head.args.size());
    for (std::size_t i = 0; i < head.args.size(); ++i) head_args_[i] = value(head.args[i], binding);
    table_.insert(head.predicate, head_args_.data());
  }
}

void Datalog::run(const std::function<bool()>& stop) {
  for (const Rule& rule : rules_) {
    if (!rule.body.empty()) continue;
    scratch_.assign(rule.num_variables + 1, 0);
    bool ok = true;
    for (const Filter& f : rule.filters) ok = ok && passes(f, scratch_.data());
    if (ok) fire(rule, scratch_.data());
  }
  while (next_ < table_.size()) {
    if (stop && next_ % 1024 == 0 && stop()) throw TimeLimitError();
    const auto atom = static_cast<std::uint32_t>(next_++);
    insert_into_indexes(atom);
    const std::uint32_t predicate = table_.predicate(atom);
    if (predicate >= triggers_.size()) continue;
    for (const Trigger& trigger : triggers_[predicate]) {
      const Rule& rule = rules_[trigger.rule];
      scratch_.assign(rule.num_variables + 1, 0);
      std::uint32_t* binding = scratch_.data();
      if (!match(trigger.plan.trigger, table_.args(atom), binding)) continue;
      bool ok = true;
      for (std::uint32_t f : trigger.plan.initial_filters) ok = ok && passes(rule.filters[f], binding);
      for (std::uint32_t f : trigger.plan.trigger.filters) ok = ok && passes(rule.filters[f], binding);
      ok = ok && members_ok(trigger.plan.initial_members, binding) && members_ok(trigger.plan.trigger.members, binding);
      if (!ok) continue;
      auto found = [this, &rule](const std::uint32_t* b) { fire(rule, b); };
      join(trigger.plan, rule.body, rule.filters, 0, binding, found);
    }
  }
}

}  // namespace artiplan::task::detail
