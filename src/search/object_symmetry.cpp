#include "search/object_symmetry.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>

namespace artiplan::search::detail {

namespace {

constexpr std::uint32_t missing = 0xFFFFFFFFU;
// Above these sizes the analysis is skipped: it grows with pairs x operators touching them.
constexpr std::size_t max_operators = 200000;
constexpr std::size_t max_effects = 200000;
constexpr std::size_t max_pairs = 4000;
constexpr std::size_t max_work = 40000000;

}  // namespace

std::size_t ObjectSymmetry::num_cliques() const {
  return num_plain_cliques_;
}
std::size_t ObjectSymmetry::num_guarded_cliques() const {
  return cliques_.size() - num_plain_cliques_;
}

std::uint32_t ObjectSymmetry::object_id(const std::string& name) const {
  const auto it = object_ids_.find(name);
  return it == object_ids_.end() ? missing : it->second;
}

std::string ObjectSymmetry::operator_key(std::uint32_t op, const std::vector<std::uint32_t>& renaming) const {
  const task::OperatorView view = task_.task.op(op);
  std::string key(view.name);
  for (const std::string& argument : view.arguments) {
    key += ' ';
    key += objects_[renaming[object_id(argument)]];
  }
  return key;
}

ObjectSymmetry::ObjectSymmetry(const CompiledTask& task) : task_(task), idle_(task) {
  const task::Task& t = task.task;
  if (t.has_axioms() || t.num_operators() > max_operators || t.num_conditional_effects() > max_effects) return;

  // Objects, facts and operators by name.
  auto intern = [&](const std::string& name) {
    const auto [it, added] = object_ids_.emplace(name, static_cast<std::uint32_t>(objects_.size()));
    if (added) objects_.push_back(name);
    return it->second;
  };
  std::vector<std::vector<std::uint32_t>> fact_objects(t.num_facts());
  std::unordered_map<std::string, task::FactId> fact_index;
  for (task::FactId f = 0; f < t.num_facts(); ++f) {
    const task::AtomView atom = t.atom(f);
    if (atom.predicate.empty()) return;  // a fact made in code: no objects to rename
    std::string key(atom.predicate);
    for (const std::string& argument : atom.arguments) {
      fact_objects[f].push_back(intern(argument));
      key += ' ' + argument;
    }
    fact_index.emplace(std::move(key), f);
  }
  const auto num_ops = static_cast<std::uint32_t>(t.num_operators());
  for (std::uint32_t op = 0; op < num_ops; ++op)
    for (const std::string& argument : t.op(op).arguments) intern(argument);
  const auto num_objects = static_cast<std::uint32_t>(objects_.size());
  std::vector<std::uint32_t> identity(num_objects);
  for (std::uint32_t i = 0; i < num_objects; ++i) identity[i] = i;
  for (std::uint32_t op = 0; op < num_ops; ++op)
    if (!operator_index_.emplace(operator_key(op, identity), op).second) return;  // ambiguous names

  // The facts of an operator, every list; the operators and the signature of every object.
  auto for_each_fact = [&](std::uint32_t op, auto&& visit) {
    const task::OperatorView view = t.op(op);
    for (const task::Literal& l : view.precondition) visit(l.fact);
    for (task::FactId f : view.add) visit(f);
    for (task::FactId f : view.del) visit(f);
    for (std::uint32_t e = 0; e < view.num_effects; ++e) {
      const task::ConditionalEffectView effect = t.effect(view.first_effect + e);
      for (const task::Literal& l : effect.condition) visit(l.fact);
      for (task::FactId f : effect.add) visit(f);
      for (task::FactId f : effect.del) visit(f);
    }
  };
  std::vector<std::vector<std::uint32_t>> touched(num_objects);
  // An object's roles: the predicates and argument positions it has facts in (operators are compared later:
  // counting them would separate the first and last objects of a static chain).
  std::vector<std::set<std::string>> roles(num_objects);
  for (task::FactId f = 0; f < t.num_facts(); ++f)
    for (std::size_t i = 0; i < fact_objects[f].size(); ++i)
      roles[fact_objects[f][i]].insert(std::string(t.atom(f).predicate) + '#' + std::to_string(i));
  std::vector<std::vector<std::uint32_t>> object_vars(num_objects);
  for (std::uint32_t v = 0; v < t.num_variables(); ++v)
    for (task::FactId f : t.variable(v).facts)
      for (std::uint32_t object : fact_objects[f])
        if (object_vars[object].empty() || object_vars[object].back() != v) object_vars[object].push_back(v);
  std::vector<std::uint32_t> stamp(num_objects, missing);
  for (std::uint32_t op = 0; op < num_ops; ++op) {
    const task::OperatorView view = t.op(op);
    auto touch = [&](std::uint32_t object) {
      if (stamp[object] == op) return;
      stamp[object] = op;
      touched[object].push_back(op);
    };
    for (const std::string& argument : view.arguments) touch(object_id(argument));
    for_each_fact(op, [&](task::FactId f) {
      for (std::uint32_t object : fact_objects[f]) touch(object);
    });
  }

  // Reachability in each variable's domain transition graph: an added fact is reached from the variable's
  // value in the operator's precondition, or from any value; a deleted one leaves for the none value.
  const auto num_vars = static_cast<std::uint32_t>(task.domain_size.size());
  reachable_.resize(num_vars);
  for (std::uint32_t v = 0; v < num_vars; ++v)
    if (task.domain_size[v] <= 64) reachable_[v].assign(task.domain_size[v], 0);
  for (std::uint32_t op = 0; op < num_ops; ++op) {
    const task::OperatorView view = t.op(op);
    auto arc = [&](std::uint32_t v, std::uint32_t from, std::uint32_t to) {
      if (reachable_[v].empty()) return;
      for (std::uint32_t x = 0; x < reachable_[v].size(); ++x)
        if (from == missing || from == x) reachable_[v][x] |= std::uint64_t{1} << to;
    };
    auto source = [&](std::uint32_t v) {
      for (const task::Literal& l : view.precondition)
        if (l.positive && t.fact(l.fact).variable == v) return t.fact(l.fact).value;
      return missing;
    };
    auto add = [&](task::FactId f, bool conditional) {
      const task::FactInfo& info = t.fact(f);
      arc(info.variable, conditional ? missing : source(info.variable), info.value);
    };
    auto del = [&](task::FactId f) {
      const task::FactInfo& info = t.fact(f);
      const task::Variable& var = t.variable(info.variable);
      if (var.has_none_value) arc(info.variable, info.value, var.none_value());
    };
    for (task::FactId f : view.add) add(f, false);
    for (task::FactId f : view.del) del(f);
    for (std::uint32_t e = 0; e < view.num_effects; ++e) {
      const task::ConditionalEffectView effect = t.effect(view.first_effect + e);
      for (task::FactId f : effect.add) add(f, true);
      for (task::FactId f : effect.del) del(f);
    }
  }
  for (std::vector<std::uint64_t>& reach : reachable_) {
    for (std::uint32_t x = 0; x < reach.size(); ++x) reach[x] |= std::uint64_t{1} << x;
    for (bool changed = true; changed;) {
      changed = false;
      for (std::uint64_t& r : reach) {
        std::uint64_t closure = r;
        for (std::uint32_t y = 0; y < reach.size(); ++y)
          if ((r >> y) & 1U) closure |= reach[y];
        if (closure != r) changed = true;
        r = closure;
      }
    }
  }

  // Candidate pairs: objects with the same roles (same predicates and argument positions, same counts).
  std::map<std::set<std::string>, std::vector<std::uint32_t>> groups;
  for (std::uint32_t o = 0; o < num_objects; ++o) groups[roles[o]].push_back(o);
  std::vector<task::Literal> goal(t.goal().begin(), t.goal().end());
  auto literal_less = [](const task::Literal& x, const task::Literal& y) {
    return x.fact != y.fact ? x.fact < y.fact : x.positive < y.positive;
  };
  std::sort(goal.begin(), goal.end(), literal_less);
  std::size_t work = 0;
  std::vector<std::uint32_t> renaming(num_objects);
  // Whether swapping a and b is a symmetry once its breakers are dead; fills `pair`.
  auto analyse = [&](std::uint32_t a, std::uint32_t b, Pair& pair) -> bool {
    if (work > max_work) return false;
    for (std::uint32_t i = 0; i < num_objects; ++i) renaming[i] = i;
    std::swap(renaming[a], renaming[b]);
    auto image = [&](task::FactId f) -> std::uint32_t {
      const std::vector<std::uint32_t>& objects = fact_objects[f];
      if (std::find(objects.begin(), objects.end(), a) == objects.end() &&
          std::find(objects.begin(), objects.end(), b) == objects.end())
        return f;
      std::string key(t.atom(f).predicate);
      for (std::uint32_t o : objects) key += ' ' + objects_[renaming[o]];
      const auto it = fact_index.find(key);
      return it == fact_index.end() ? missing : it->second;
    };
    pair.a = a;
    pair.b = b;
    // The goal onto itself (first: it rules out most pairs of tasks whose goal names its objects).
    bool ok = true;
    for (const task::Literal& l : goal) {
      const std::uint32_t f = image(l.fact);
      if (f == missing || !std::binary_search(goal.begin(), goal.end(), task::Literal{f, l.positive}, literal_less))
        ok = false;
    }
    if (!ok) return false;
    // Variables onto variables, values onto values.
    std::vector<std::uint32_t> vars = object_vars[a];
    vars.insert(vars.end(), object_vars[b].begin(), object_vars[b].end());
    std::sort(vars.begin(), vars.end());
    vars.erase(std::unique(vars.begin(), vars.end()), vars.end());
    for (std::uint32_t v : vars) {
      if (!ok) break;
      const task::Variable& var = t.variable(v);
      std::vector<std::uint32_t> table(task.domain_size[v]);
      std::uint32_t to = missing;
      bool identity = true;
      for (std::uint32_t value = 0; value < var.facts.size() && ok; ++value) {
        const std::uint32_t f = image(var.facts[value]);
        if (f == missing) {
          ok = false;
          break;
        }
        const task::FactInfo& info = t.fact(f);
        if (to == missing) to = info.variable;
        if (info.variable != to) ok = false;
        table[value] = info.value;
        identity = identity && to == v && info.value == value;
      }
      if (!ok) break;
      if (to == missing) continue;
      const task::Variable& target = t.variable(to);
      if (target.facts.size() != var.facts.size() || target.has_none_value != var.has_none_value) {
        ok = false;
        break;
      }
      if (var.has_none_value) table[var.none_value()] = target.none_value();
      if (identity) continue;
      pair.moves.push_back({v, to, static_cast<std::uint32_t>(value_tables_.size())});
      value_tables_.insert(value_tables_.end(), table.begin(), table.end());
    }
    if (!ok || pair.moves.empty()) return false;
    std::stable_sort(pair.moves.begin(), pair.moves.end(), [&](const Move& x, const Move& y) {
      return task.layout.word_of(x.to_var) < task.layout.word_of(y.to_var);
    });
    for (std::uint32_t k = 0; k < pair.moves.size(); ++k) {
      const std::uint32_t w = task.layout.word_of(pair.moves[k].to_var);
      if (pair.words.empty() || pair.words.back() != w) {
        pair.words.push_back(w);
        pair.word_end.push_back(k);
      }
      pair.word_end.back() = k + 1;
    }
    // Every operator touching a or b onto one with the renamed precondition, effects and cost.
    // An operator's precondition, effects and cost as one sequence (facts renamed when `rename`); false when
    // a renamed fact does not exist.
    auto shape = [&](std::uint32_t op, bool rename, std::vector<std::int64_t>& out) {
      out.clear();
      bool complete = true;
      const task::OperatorView view = t.op(op);
      auto fact = [&](task::FactId f) -> std::int64_t {
        if (!rename) return f;
        const std::uint32_t g = image(f);
        complete = complete && g != missing;
        return g;
      };
      auto sorted_literals = [&](std::span<const task::Literal> literals) {
        std::vector<std::int64_t> v;
        for (const task::Literal& l : literals) v.push_back(fact(l.fact) * 2 + (l.positive ? 1 : 0));
        std::sort(v.begin(), v.end());
        return v;
      };
      auto sorted_facts = [&](std::span<const task::FactId> facts) {
        std::vector<std::int64_t> v;
        for (task::FactId f : facts) v.push_back(fact(f));
        std::sort(v.begin(), v.end());
        return v;
      };
      auto append = [&](std::vector<std::int64_t> part) {
        out.push_back(-2 - static_cast<std::int64_t>(part.size()));
        out.insert(out.end(), part.begin(), part.end());
      };
      out.push_back(view.cost);
      append(sorted_literals(view.precondition));
      append(sorted_facts(view.add));
      append(sorted_facts(view.del));
      std::vector<std::vector<std::int64_t>> effects;
      for (std::uint32_t e = 0; e < view.num_effects; ++e) {
        const task::ConditionalEffectView effect = t.effect(view.first_effect + e);
        std::vector<std::int64_t> one = sorted_literals(effect.condition);
        one.push_back(-1);
        for (std::int64_t f : sorted_facts(effect.add)) one.push_back(f);
        one.push_back(-1);
        for (std::int64_t f : sorted_facts(effect.del)) one.push_back(f);
        effects.push_back(std::move(one));
      }
      std::sort(effects.begin(), effects.end());
      for (std::vector<std::int64_t>& effect : effects) append(std::move(effect));
      work += out.size();
      return complete;
    };
    std::vector<std::uint32_t> ops = touched[a];
    ops.insert(ops.end(), touched[b].begin(), touched[b].end());
    std::sort(ops.begin(), ops.end());
    ops.erase(std::unique(ops.begin(), ops.end()), ops.end());
    std::vector<std::int64_t> mine, theirs;
    for (std::uint32_t op : ops) {
      if (!task.operators[op].satisfiable) continue;
      const auto it = operator_index_.find(operator_key(op, renaming));
      bool matches = it != operator_index_.end();
      if (matches) {
        matches = shape(op, true, mine);
        shape(it->second, false, theirs);
        matches = matches && mine == theirs;
      }
      if (matches) continue;
      // A breaker that can never be ruled out (no precondition on a variable whose reachability is known)
      // makes the pair useless.
      bool can_die = false;
      for (const Condition& c : task.span(task.operators[op].precondition))
        can_die = can_die || (c.equal && !reachable_[c.var].empty());
      if (!can_die) {
        ok = false;
        break;
      }
      pair.breakers.push_back(op);
    }
    if (!ok) return false;
    group_breakers(pair.breakers, pair.guards, [](std::uint32_t) { return true; });
    return true;
  };
  find_pairs_and_cliques(groups, object_vars, analyse);
  if (work > max_work) {  // an incomplete analysis is not used
    pairs_.clear();
    cliques_.clear();
  }
  num_plain_cliques_ = static_cast<std::uint32_t>(cliques_.size());
  clique_of_var_.assign(num_vars, missing);
  guarded_clique_of_var_.assign(num_vars, missing);
  find_guarded_cliques(object_vars, [&](std::uint32_t op, std::uint32_t object) {
    return std::binary_search(touched[object].begin(), touched[object].end(), op);
  });
  op_objects_begin_.push_back(0);
  for (std::uint32_t op = 0; op < num_ops; ++op) {
    for (const std::string& argument : t.op(op).arguments) op_objects_.push_back(object_id(argument));
    op_objects_begin_.push_back(static_cast<std::uint32_t>(op_objects_.size()));
  }
  pairs_of_var_.resize(num_vars);
  pairs_moving_var_.resize(num_vars);
  for (std::uint32_t p = 0; p < pairs_.size(); ++p) {
    auto add = [p](std::vector<std::uint32_t>& pairs) {
      if (pairs.empty() || pairs.back() != p) pairs.push_back(p);
    };
    for (const Move& m : pairs_[p].moves)
      for (const std::uint32_t v : {m.from_var, m.to_var}) {
        add(pairs_of_var_[v]);
        add(pairs_moving_var_[v]);
      }
    // A guard's variable, not every precondition of every breaker: in childsnack each sandwich's variable is
    // a precondition of the breakers of all bread and content pairs, and every step would try them all.
    for (const Guard& guard : pairs_[p].guards) add(pairs_of_var_[guard.var]);
  }
  for (std::uint32_t c = 0; c < cliques_.size(); ++c)
    for (const std::uint32_t v : cliques_[c].vars) {
      if (clique_of_var_[v] == missing) clique_of_var_[v] = c;
      if (c >= num_plain_cliques_) guarded_clique_of_var_[v] = c;
    }
  vars_of_word_.resize(task.layout.words());
  for (std::uint32_t v = 0; v < num_vars; ++v) vars_of_word_[task.layout.word_of(v)].push_back(v);
  // Junk is looked for among the members of cliques: objects a task has spares of. (Objects in pairs only can
  // be counters, such as cave diving's quantities, whose moves are all reversible.) Variables naming them are
  // not frozen: the guarded cliques read which values they have.
  std::set<std::uint32_t> interchangeable;
  for (const Clique& clique : cliques_) interchangeable.insert(clique.objects.begin(), clique.objects.end());
  std::vector<std::string> names;
  std::vector<std::vector<std::uint32_t>> operators_naming;
  for (const std::uint32_t object : interchangeable) {
    names.push_back(objects_[object]);
    operators_naming.push_back(touched[object]);
  }
  idle_.set_interchangeable(names, operators_naming);
}

bool ObjectSymmetry::plain_exchange(const Pair& pair, const std::vector<std::vector<std::uint32_t>>& object_vars,
                                    std::vector<std::uint32_t>& a_vars, std::vector<std::uint32_t>& b_vars) const {
  std::vector<std::pair<std::uint32_t, std::uint64_t>> shared;
  return guarded_exchange(pair, object_vars, a_vars, b_vars, shared) && shared.empty();
}

void ObjectSymmetry::find_pairs_and_cliques(const std::map<std::set<std::string>, std::vector<std::uint32_t>>& groups,
                                            const std::vector<std::vector<std::uint32_t>>& object_vars,
                                            const std::function<bool(std::uint32_t, std::uint32_t, Pair&)>& analyse) {
  std::size_t analysed = 0;
  std::vector<std::uint32_t> root_vars, a_vars, b_vars;
  for (const auto& [roles, members] : groups) {
    // What the clique search found about pairs it did not take, for the pairs across cliques.
    std::map<std::pair<std::uint32_t, std::uint32_t>, Pair> valid_pairs;
    std::set<std::pair<std::uint32_t, std::uint32_t>> refused;
    // Cliques first: each from the first object left, with every object whose swap with it is clean.
    std::vector<std::vector<std::uint32_t>> blocks;
    std::vector<std::uint32_t> left = members;
    while (!left.empty() && analysed < max_pairs) {
      const std::uint32_t root = left.front();
      Clique clique;
      clique.objects.push_back(root);
      std::vector<std::uint32_t> rest;
      for (std::size_t i = 1; i < left.size(); ++i) {
        Pair pair;
        const std::size_t tables = value_tables_.size();
        ++analysed;
        const bool valid = analyse(root, left[i], pair);
        const bool clean = valid && pair.breakers.empty() && plain_exchange(pair, object_vars, a_vars, b_vars) &&
                           (clique.objects.size() == 1 || a_vars == root_vars);
        if (!clean) {
          rest.push_back(left[i]);
          if (valid) {
            valid_pairs.emplace(std::pair{root, left[i]}, std::move(pair));
          } else {
            value_tables_.resize(tables);
            refused.emplace(root, left[i]);
          }
          continue;
        }
        value_tables_.resize(tables);  // a clique's swaps need no tables
        if (clique.objects.size() == 1) {
          root_vars = a_vars;
          clique.width = static_cast<std::uint32_t>(a_vars.size());
          clique.vars = a_vars;
        }
        clique.objects.push_back(left[i]);
        clique.vars.insert(clique.vars.end(), b_vars.begin(), b_vars.end());
      }
      blocks.push_back(clique.objects);
      if (clique.objects.size() > 1) cliques_.push_back(std::move(clique));
      left.swap(rest);
    }
    // Then the pairs across cliques (in childsnack, a gluten-free bread and another: a symmetry once the
    // gluten-free one is used).
    for (std::size_t x = 0; x < blocks.size(); ++x)
      for (std::size_t y = x + 1; y < blocks.size(); ++y)
        for (const std::uint32_t a : blocks[x])
          for (const std::uint32_t b : blocks[y]) {
            const std::pair key{std::min(a, b), std::max(a, b)};
            if (const auto known = valid_pairs.find(key); known != valid_pairs.end()) {
              pairs_.push_back(std::move(known->second));
              continue;
            }
            if (refused.count(key) != 0) continue;
            if (analysed >= max_pairs) return;
            ++analysed;
            Pair pair;
            const std::size_t tables = value_tables_.size();
            if (analyse(key.first, key.second, pair))
              pairs_.push_back(std::move(pair));
            else
              value_tables_.resize(tables);
          }
  }
}

namespace {

bool row_less(const std::vector<std::uint32_t>& keys, std::uint32_t width, std::uint32_t i, std::uint32_t j) {
  const auto x = keys.begin() + static_cast<std::ptrdiff_t>(i * width);
  const auto y = keys.begin() + static_cast<std::ptrdiff_t>(j * width);
  return std::lexicographical_compare(x, x + width, y, y + width);
}

}  // namespace

bool ObjectSymmetry::sort_rows(const Word* state, std::uint32_t c, Workspace& workspace) const {
  const Clique& clique = cliques_[c];
  taking_part(state, c, workspace);
  const std::vector<std::uint32_t>& members = workspace.members;
  const auto n = static_cast<std::uint32_t>(members.size());
  std::vector<std::uint32_t>& keys = workspace.keys;
  keys.resize(clique.vars.size());
  for (const std::uint32_t m : members)
    for (std::uint32_t k = m * clique.width; k < (m + 1) * clique.width; ++k)
      keys[k] = task_.layout.get(state, clique.vars[k]);
  std::vector<std::uint32_t>& order = workspace.order;
  bool sorted = true;
  for (std::uint32_t i = 1; i < n && sorted; ++i) sorted = !row_less(keys, clique.width, members[i], members[i - 1]);
  if (sorted) return false;
  order = members;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t i, std::uint32_t j) { return row_less(keys, clique.width, i, j); });
  return true;
}

template <class Moved>
void ObjectSymmetry::sort_clique(Word* state, std::uint32_t c, Workspace& workspace, std::vector<Swap>* swaps,
                                 Moved&& moved) const {
  if (!sort_rows(state, c, workspace)) return;
  const Clique& clique = cliques_[c];
  const std::vector<std::uint32_t>& members = workspace.members;
  const auto n = static_cast<std::uint32_t>(clique.objects.size());
  // Position members[i] gets row order[i]; each swap puts one row in place (fewer swaps than members).
  std::vector<std::uint32_t>& at = workspace.at_position;
  std::vector<std::uint32_t>& where = workspace.position_of;
  at.resize(n);
  where.resize(n);
  for (const std::uint32_t m : members) at[m] = where[m] = m;
  for (std::uint32_t i = 0; i < members.size(); ++i) {
    const std::uint32_t target = members[i], row = workspace.order[i], p = where[row];
    if (p == target) continue;
    for (std::uint32_t k = 0; k < clique.width; ++k) {
      const std::uint32_t vt = clique.vars[target * clique.width + k], vp = clique.vars[p * clique.width + k];
      const std::uint32_t xt = task_.layout.get(state, vt), xp = task_.layout.get(state, vp);
      task_.layout.set(state, vt, xp);
      task_.layout.set(state, vp, xt);
      moved(vt);
      moved(vp);
    }
    if (swaps != nullptr) swaps->emplace_back(clique.objects[target], clique.objects[p]);
    const std::uint32_t displaced = at[target];
    at[target] = row;
    at[p] = displaced;
    where[row] = target;
    where[displaced] = p;
  }
}

bool ObjectSymmetry::dead_outside_rows(const Word* state, std::uint32_t op, std::uint32_t c) const {
  const CompiledOperator& o = task_.operators[op];
  if (!o.satisfiable) return true;
  for (const Condition& cond : task_.span(o.precondition)) {
    if (!cond.equal || reachable_[cond.var].empty() || guarded_clique_of_var_[cond.var] == c) continue;
    if (unreachable(state, cond.var, cond.value)) return true;
  }
  return false;
}

void ObjectSymmetry::taking_part(const Word* state, std::uint32_t c, Workspace& workspace) const {
  const Clique& clique = cliques_[c];
  std::vector<std::uint32_t>& members = workspace.members;
  members.clear();
  const auto n = static_cast<std::uint32_t>(clique.objects.size());
  if (clique.conditions.empty()) {
    for (std::uint32_t i = 0; i < n; ++i) members.push_back(i);
    return;
  }
  workspace.member_hint.resize(num_member_hints_, 0);
  for (std::uint32_t i = 0; i < n; ++i) {
    const MemberCondition& condition = clique.conditions[i];
    bool free = true;
    for (const auto& [var, values] : condition.moved_values)
      free = free && ((values >> task_.layout.get(state, var)) & 1U) == 0;
    free = free && breakers_dead(
                       state, condition, [&](std::uint32_t op) { return dead_outside_rows(state, op, c); },
                       workspace.member_hint[clique.first_hint + i]);
    if (free) members.push_back(i);
  }
}

void ObjectSymmetry::group_breakers(std::vector<std::uint32_t>& breakers, std::vector<Guard>& guards,
                                    const std::function<bool(std::uint32_t)>& usable) const {
  // Greedy cover: the precondition most uncovered breakers share guards them, until none is left.
  std::vector<std::uint32_t> left = breakers, grouped;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> count;
  auto killable = [&](const Condition& c) { return c.equal && !reachable_[c.var].empty() && usable(c.var); };
  while (!left.empty()) {
    count.clear();
    for (std::uint32_t op : left)
      for (const Condition& c : task_.span(task_.operators[op].precondition))
        if (killable(c)) ++count[{c.var, c.value}];
    if (count.empty()) throw std::logic_error("object symmetry: a breaker without a guard");
    const auto best =
        std::max_element(count.begin(), count.end(), [](const auto& x, const auto& y) { return x.second < y.second; });
    Guard guard{best->first.first, best->first.second, static_cast<std::uint32_t>(grouped.size()), 0};
    std::vector<std::uint32_t> rest;
    for (std::uint32_t op : left) {
      bool has = false;
      for (const Condition& c : task_.span(task_.operators[op].precondition))
        has = has || (killable(c) && c.var == guard.var && c.value == guard.value);
      (has ? grouped : rest).push_back(op);
    }
    guard.end = static_cast<std::uint32_t>(grouped.size());
    guards.push_back(guard);
    left.swap(rest);
  }
  breakers.swap(grouped);
}

int ObjectSymmetry::compare_image(const Word* state, const Pair& pair, std::vector<Word>& image) const {
  // The image differs from the state only in the pair's words: compare them in order, each built just before,
  // and stop at the first that differs.
  for (std::uint32_t i = 0, k = 0; i < pair.words.size(); ++i) {
    const std::uint32_t w = pair.words[i];
    image[w] = state[w];
    for (; k < pair.word_end[i]; ++k) {
      const Move& m = pair.moves[k];
      task_.layout.set(image.data(), m.to_var, value_tables_[m.table + task_.layout.get(state, m.from_var)]);
    }
    if (image[w] != state[w]) return image[w] < state[w] ? -1 : 1;
  }
  return 0;
}

bool ObjectSymmetry::unreachable(const Word* state, std::uint32_t var, std::uint32_t value) const {
  return ((reachable_[var][task_.layout.get(state, var)] >> value) & 1U) == 0;
}

void ObjectSymmetry::new_dead_cache(Workspace& workspace) const {
  workspace.stamp.resize(task_.operators.size(), 0);
  workspace.dead.resize(task_.operators.size(), 0);
  if (++workspace.call == 0) {
    std::fill(workspace.stamp.begin(), workspace.stamp.end(), 0);
    workspace.call = 1;
  }
}

bool ObjectSymmetry::dead_cached(const Word* state, std::uint32_t op, Workspace& workspace) const {
  if (workspace.stamp[op] != workspace.call) {
    workspace.stamp[op] = workspace.call;
    workspace.dead[op] = dead(state, op) ? 1 : 0;
  }
  return workspace.dead[op] != 0;
}

bool ObjectSymmetry::dead(const Word* state, std::uint32_t op) const {
  const CompiledOperator& o = task_.operators[op];
  if (!o.satisfiable) return true;
  for (const Condition& c : task_.span(o.precondition)) {
    if (!c.equal || reachable_[c.var].empty()) continue;
    if (unreachable(state, c.var, c.value)) return true;
  }
  return false;
}

template <class Breakers, class OpDead>
bool ObjectSymmetry::breakers_dead(const Word* state, const Breakers& set, OpDead&& op_dead,
                                   std::uint32_t& hint) const {
  if (hint < set.breakers.size() && !op_dead(set.breakers[hint])) return false;
  for (const Guard& guard : set.guards) {
    if (unreachable(state, guard.var, guard.value)) continue;
    for (std::uint32_t k = guard.begin; k < guard.end; ++k)
      if (!op_dead(set.breakers[k])) {
        hint = k;
        return false;
      }
  }
  return true;
}

void ObjectSymmetry::canonicalise(Word* state, Workspace& workspace, std::vector<Swap>* swaps,
                                  const Word* parent) const {
  workspace.dead_end = idle_.clear_idle(state, workspace.idle, parent, workspace.clearing);
  if (empty()) return;
  const std::uint32_t words = task_.layout.words();
  std::vector<Word>& image = workspace.image;
  image.resize(words);
  workspace.alive_hint.resize(pairs_.size(), 0);
  // Whether an operator is dead in `state`, computed once per state (a new call number after every swap).
  auto next_call = [&] { new_dead_cache(workspace); };
  next_call();
  auto dead_here = [&](std::uint32_t op) { return dead_cached(state, op, workspace); };
  // Cliques are sorted, and pairs swapped while that makes the packed state smaller; the cap on rounds bounds
  // the cost. Only what the variables changed since last time can affect is tried again: every clique and pair
  // at first, or from a canonical parent those of the variables the step changed; then those of the
  // variables each swap wrote. pair_stamp[q] is the round whose queue q is in.
  std::vector<std::uint32_t>& queue = workspace.queue;
  std::vector<std::uint32_t>& next_queue = workspace.next_queue;
  std::vector<std::uint8_t>& dirty = workspace.clique_dirty;
  constexpr std::uint32_t max_rounds = 64;
  workspace.pair_stamp.assign(pairs_.size(), 0);
  dirty.assign(cliques_.size(), parent == nullptr ? 1 : 0);
  // Which members of a guarded clique take part depends on variables outside its rows: sorted every time.
  std::fill(dirty.begin() + num_plain_cliques_, dirty.end(), 1);
  auto queue_pairs = [&](const std::vector<std::uint32_t>& pairs, std::uint32_t round,
                         std::vector<std::uint32_t>& into) {
    for (const std::uint32_t q : pairs)
      if (workspace.pair_stamp[q] != round) {
        workspace.pair_stamp[q] = round;
        into.push_back(q);
      }
  };
  // What a changed variable can affect: the pairs by `pairs_by_var`, and its clique.
  auto enqueue = [&](std::uint32_t var, std::uint32_t round, std::vector<std::uint32_t>& into,
                     const std::vector<std::vector<std::uint32_t>>& pairs_by_var) {
    queue_pairs(pairs_by_var[var], round, into);
    if (clique_of_var_[var] != missing) dirty[clique_of_var_[var]] = 1;
  };
  queue.clear();
  if (parent == nullptr) {
    for (std::uint32_t p = 0; p < pairs_.size(); ++p) queue.push_back(p);
  } else {
    for (std::uint32_t w = 0; w < words; ++w) {
      if (state[w] == parent[w]) continue;
      for (const std::uint32_t v : vars_of_word_[w])
        if (task_.layout.get(state, v) != task_.layout.get(parent, v)) enqueue(v, 1, queue, pairs_of_var_);
    }
  }
  // Sorting a clique and swapping a pair that moves its variables (childsnack's trays, whose swap renames the
  // trays in the sandwiches' values) can undo each other, so the cliques are sorted before the pairs and once
  // after: equivalent states that differ by a permutation within cliques still end the same.
  auto sort_dirty_cliques = [&](bool then_pairs) {
    for (std::uint32_t c = 0; c < cliques_.size(); ++c) {
      if (dirty[c] == 0) continue;
      dirty[c] = 0;
      bool swapped = false;
      sort_clique(state, c, workspace, swaps, [&](std::uint32_t var) {
        swapped = true;
        if (then_pairs) queue_pairs(pairs_moving_var_[var], 1, queue);
      });
      if (swapped) next_call();
    }
  };
  sort_dirty_cliques(true);
  for (std::uint32_t round = 1; round <= max_rounds && !queue.empty(); ++round) {
    next_queue.clear();
    for (const std::uint32_t p : queue) {
      const Pair& pair = pairs_[p];
      if (compare_image(state, pair, image) >= 0) continue;
      if (!breakers_dead(state, pair, dead_here, workspace.alive_hint[p])) continue;
      std::copy(state, state + words, image.begin());
      for (const Move& m : pair.moves)
        task_.layout.set(image.data(), m.to_var, value_tables_[m.table + task_.layout.get(state, m.from_var)]);
      if (!breakers_dead(
              image.data(), pair, [&](std::uint32_t op) { return dead(image.data(), op); }, workspace.alive_hint[p]))
        continue;
      std::copy(image.begin(), image.end(), state);
      if (swaps != nullptr) swaps->emplace_back(pair.a, pair.b);
      next_call();
      for (const Move& m : pair.moves) enqueue(m.to_var, round + 1, next_queue, pairs_moving_var_);
    }
    queue.swap(next_queue);
  }
  std::fill(dirty.begin() + num_plain_cliques_, dirty.end(), 1);
  sort_dirty_cliques(false);
}

void ObjectSymmetry::drop_symmetric_operators(const Word* state, std::vector<std::uint32_t>& ops,
                                              Workspace& workspace) const {
  if (empty() || ops.size() < 2) return;
  // The pairs whose swap maps `state` onto itself (with their breakers dead: a symmetry of all that can follow).
  std::vector<std::vector<std::uint32_t>>& twins = workspace.smaller_twins;
  twins.resize(objects_.size());
  for (const std::uint32_t o : workspace.objects_with_twins) twins[o].clear();
  workspace.objects_with_twins.clear();
  auto add_twins = [&](std::uint32_t low, std::uint32_t high) {
    if (twins[high].empty()) workspace.objects_with_twins.push_back(high);
    twins[high].push_back(low);
  };
  // In a clique, the objects with equal rows: each is the twin of the previous one with its row.
  for (std::uint32_t c = 0; c < cliques_.size(); ++c) {
    const Clique& clique = cliques_[c];
    if (!sort_rows(state, c, workspace)) workspace.order = workspace.members;
    for (std::uint32_t i = 1; i < workspace.order.size(); ++i) {
      const std::uint32_t x = workspace.order[i - 1], y = workspace.order[i];
      if (!row_less(workspace.keys, clique.width, x, y)) add_twins(clique.objects[x], clique.objects[y]);
    }
  }
  std::vector<Word>& image = workspace.image;
  image.resize(task_.layout.words());
  workspace.alive_hint.resize(pairs_.size(), 0);
  new_dead_cache(workspace);  // pairs share breakers (cave diving's quantities: a thousand each)
  for (std::uint32_t p = 0; p < pairs_.size(); ++p) {
    const Pair& pair = pairs_[p];
    if (compare_image(state, pair, image) != 0 ||
        !breakers_dead(
            state, pair, [&](std::uint32_t op) { return dead_cached(state, op, workspace); }, workspace.alive_hint[p]))
      continue;
    add_twins(std::min(pair.a, pair.b), std::max(pair.a, pair.b));
  }
  if (workspace.objects_with_twins.empty()) return;
  // An operator naming `high` but not its twin `low` has the image naming `low` instead, applicable too. Each such
  // step lowers the objects named, so a chain of them ends at an operator that is kept.
  auto redundant = [&](std::uint32_t op) {
    const std::uint32_t* begin = op_objects_.data() + op_objects_begin_[op];
    const std::uint32_t* end = op_objects_.data() + op_objects_begin_[op + 1];
    for (const std::uint32_t* x = begin; x != end; ++x)
      for (const std::uint32_t low : twins[*x])
        if (std::find(begin, end, low) == end) return true;
    return false;
  };
  ops.erase(std::remove_if(ops.begin(), ops.end(), redundant), ops.end());
}

std::vector<std::uint32_t> ObjectSymmetry::original_plan(const std::vector<const Word*>& states,
                                                         const std::vector<std::uint32_t>& ops,
                                                         IdleVariables::Clearing clearing) const {
  const auto num_objects = static_cast<std::uint32_t>(objects_.size());
  // The original object playing each canonical object's role.
  std::vector<std::uint32_t> from_canonical(num_objects);
  for (std::uint32_t i = 0; i < num_objects; ++i) from_canonical[i] = i;
  Transition transition(task_);
  const std::uint32_t words = task_.layout.words();
  std::vector<Word> next(words);
  Workspace workspace;
  workspace.clearing = clearing;
  std::vector<std::uint32_t> plan;
  std::vector<Swap> swaps;
  for (std::size_t k = 0; k < ops.size(); ++k) {
    const auto it = operator_index_.find(operator_key(ops[k], from_canonical));
    if (it == operator_index_.end()) throw std::logic_error("object symmetry: an operator has no original");
    plan.push_back(it->second);
    // As the search computed it: from scratch after the initial state, from the canonical parent after others.
    transition.apply(states[k], ops[k], next.data());
    swaps.clear();
    canonicalise(next.data(), workspace, &swaps, k == 0 ? nullptr : states[k]);
    if (k + 1 < states.size() && !std::equal(next.begin(), next.end(), states[k + 1]))
      throw std::logic_error("object symmetry: a stored state is not the canonical successor");
    for (const auto& [a, b] : swaps) std::swap(from_canonical[a], from_canonical[b]);
  }
  // Replay in the original space: the mapped plan must reach the goal.
  std::vector<Word> state(words), successor(words);
  transition.initial_state(state.data());
  for (std::uint32_t op : plan) {
    for (const Condition& c : task_.span(task_.operators[op].precondition))
      if (!task_.satisfied(state.data(), c)) throw std::logic_error("object symmetry: a mapped step is not applicable");
    transition.apply(state.data(), op, successor.data());
    state.swap(successor);
  }
  if (!task_.is_goal(state.data())) throw std::logic_error("object symmetry: the mapped plan misses the goal");
  return plan;
}

}  // namespace artiplan::search::detail
