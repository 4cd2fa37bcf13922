// Guarded cliques of interchangeable objects (object_symmetry.hpp): objects that become interchangeable once
// their own breakers can no longer apply, kept in sorted order among the members that are free of them.

#include <algorithm>
#include <map>
#include <set>

#include "search/object_symmetry.hpp"

namespace artiplan::search::detail {

bool ObjectSymmetry::guarded_exchange(const Pair& pair, const std::vector<std::vector<std::uint32_t>>& object_vars,
                                      std::vector<std::uint32_t>& a_vars, std::vector<std::uint32_t>& b_vars,
                                      std::vector<std::pair<std::uint32_t, std::uint64_t>>& shared) const {
  auto owns = [&](std::uint32_t object, std::uint32_t var) {
    return std::binary_search(object_vars[object].begin(), object_vars[object].end(), var);
  };
  std::vector<std::pair<std::uint32_t, std::uint32_t>> forward, backward;  // (variable of a, variable of b)
  shared.clear();
  for (const Move& m : pair.moves) {
    const std::uint32_t size = task_.domain_size[m.from_var];
    if (m.from_var == m.to_var) {
      // A variable of several objects whose values the swap renames: a swap that fixes its value is plain.
      if (size > 64) return false;
      std::uint64_t moved = 0;
      for (std::uint32_t x = 0; x < size; ++x)
        if (value_tables_[m.table + x] != x) moved |= std::uint64_t{1} << x;
      shared.emplace_back(m.from_var, moved);
      continue;
    }
    if (task_.domain_size[m.to_var] != size) return false;
    for (std::uint32_t x = 0; x < size; ++x)
      if (value_tables_[m.table + x] != x) return false;
    const bool from_a = owns(pair.a, m.from_var) && !owns(pair.b, m.from_var);
    const bool to_a = owns(pair.a, m.to_var) && !owns(pair.b, m.to_var);
    const bool from_b = owns(pair.b, m.from_var) && !owns(pair.a, m.from_var);
    const bool to_b = owns(pair.b, m.to_var) && !owns(pair.a, m.to_var);
    if (from_a && to_b)
      forward.emplace_back(m.from_var, m.to_var);
    else if (from_b && to_a)
      backward.emplace_back(m.to_var, m.from_var);
    else
      return false;
  }
  std::sort(forward.begin(), forward.end());
  std::sort(backward.begin(), backward.end());
  if (forward != backward || forward.empty()) return false;
  a_vars.clear();
  b_vars.clear();
  for (const auto& [va, vb] : forward) {
    a_vars.push_back(va);
    b_vars.push_back(vb);
  }
  return true;
}

void ObjectSymmetry::find_guarded_cliques(const std::vector<std::vector<std::uint32_t>>& object_vars,
                                          const std::function<bool(std::uint32_t, std::uint32_t)>& touches) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> pair_of;
  std::set<std::uint32_t> paired;
  for (std::uint32_t p = 0; p < pairs_.size(); ++p) {
    pair_of[{std::min(pairs_[p].a, pairs_[p].b), std::max(pairs_[p].a, pairs_[p].b)}] = p;
    paired.insert(pairs_[p].a);
    paired.insert(pairs_[p].b);
  }
  // In some guarded clique's rows already. A plain clique's rows may be shared: sorting either clique applies a
  // symmetry, and what a guarded clique's breakers need is judged outside its own rows only.
  std::set<std::uint32_t> used_vars;
  std::set<std::uint32_t> placed;  // objects in a guarded clique
  std::vector<std::uint32_t> a_vars, b_vars;
  std::vector<std::pair<std::uint32_t, std::uint64_t>> shared;

  // The swap of objects x < y as a map from variable to variable and the values it moves in shared variables;
  // false when it is not such an exchange.
  struct Exchange {
    std::map<std::uint32_t, std::uint32_t> vars;  // both directions
    std::map<std::uint32_t, std::uint64_t> moved;
    std::uint32_t pair = 0;
  };
  auto exchange = [&](std::uint32_t x, std::uint32_t y, Exchange& out) {
    const auto it = pair_of.find({std::min(x, y), std::max(x, y)});
    if (it == pair_of.end() || !guarded_exchange(pairs_[it->second], object_vars, a_vars, b_vars, shared)) return false;
    out = Exchange{};
    out.pair = it->second;
    for (std::size_t k = 0; k < a_vars.size(); ++k) {
      out.vars[a_vars[k]] = b_vars[k];
      out.vars[b_vars[k]] = a_vars[k];
    }
    for (const auto& [var, values] : shared) out.moved[var] |= values;
    return true;
  };

  // The objects in most pairs first: a clique of many takes its rows before a smaller one can claim them.
  std::vector<std::uint32_t> roots(paired.begin(), paired.end());
  std::map<std::uint32_t, std::uint32_t> num_pairs_of;
  for (const Pair& pair : pairs_) {
    ++num_pairs_of[pair.a];
    ++num_pairs_of[pair.b];
  }
  std::stable_sort(roots.begin(), roots.end(),
                   [&](std::uint32_t x, std::uint32_t y) { return num_pairs_of[x] > num_pairs_of[y]; });
  for (const std::uint32_t root : roots) {
    if (placed.count(root) != 0) continue;
    // Members: objects whose exchange with the root and with every member before them lines up their rows.
    std::vector<std::uint32_t> objects{root};
    std::vector<std::vector<std::uint32_t>> rows;
    std::set<std::uint32_t> row_vars;
    for (const std::uint32_t x : paired) {
      if (x == root || placed.count(x) != 0) continue;
      Exchange with_root;
      if (!exchange(root, x, with_root)) continue;
      std::vector<std::uint32_t> root_row, row;
      for (const auto& [from, to] : with_root.vars)
        if (std::binary_search(object_vars[root].begin(), object_vars[root].end(), from) &&
            !std::binary_search(object_vars[x].begin(), object_vars[x].end(), from)) {
          root_row.push_back(from);
          row.push_back(to);
        }
      if (rows.empty()) {
        bool fresh = true;
        for (const std::uint32_t v : root_row) fresh = fresh && used_vars.count(v) == 0;
        if (!fresh) break;
        rows.push_back(root_row);
        row_vars.insert(root_row.begin(), root_row.end());
      } else if (root_row != rows.front()) {
        continue;
      }
      bool fits = true;
      for (const std::uint32_t v : row) fits = fits && row_vars.count(v) == 0 && used_vars.count(v) == 0;
      for (std::size_t m = 1; m < objects.size() && fits; ++m) {
        Exchange between;
        fits = exchange(objects[m], x, between) && between.vars.size() == 2 * row.size();
        for (std::size_t k = 0; k < row.size() && fits; ++k) {
          const auto it = between.vars.find(rows[m][k]);
          fits = it != between.vars.end() && it->second == row[k];
        }
      }
      if (!fits) continue;
      objects.push_back(x);
      rows.push_back(row);
      row_vars.insert(row.begin(), row.end());
    }
    if (objects.size() < 2) continue;
    // Keeps the members at `indices`, in that order, with their rows.
    auto keep_members = [&](const std::vector<std::uint32_t>& indices) {
      std::vector<std::uint32_t> kept_objects;
      std::vector<std::vector<std::uint32_t>> kept_rows;
      for (const std::uint32_t i : indices) {
        kept_objects.push_back(objects[i]);
        kept_rows.push_back(rows[i]);
      }
      objects.swap(kept_objects);
      rows.swap(kept_rows);
    };
    std::vector<std::uint32_t> by_id(objects.size());  // members in increasing order, as cliques hold them
    for (std::uint32_t i = 0; i < by_id.size(); ++i) by_id[i] = i;
    std::sort(by_id.begin(), by_id.end(), [&](std::uint32_t i, std::uint32_t j) { return objects[i] < objects[j]; });
    keep_members(by_id);

    // What each member's swaps move in the shared variables, and its breakers; a member whose breakers have no
    // guard outside the rows can never take part, and is left out (then the rest are computed again).
    std::vector<MemberCondition> conditions;
    for (bool changed = true; changed && objects.size() >= 2;) {
      changed = false;
      const std::size_t n = objects.size();
      std::vector<std::vector<Exchange>> ex(n, std::vector<Exchange>(n));
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j) {
          exchange(objects[i], objects[j], ex[i][j]);
          ex[j][i] = ex[i][j];
        }
      std::vector<std::map<std::uint32_t, std::uint64_t>> own(n);  // values a member's every swap moves
      for (std::size_t i = 0; i < n; ++i) {
        std::set<std::uint32_t> vars;
        for (std::size_t j = 0; j < n; ++j)
          if (j != i)
            for (const auto& [var, values] : ex[i][j].moved) vars.insert(var);
        for (const std::uint32_t var : vars) {
          std::uint64_t values = ~std::uint64_t{0};
          for (std::size_t j = 0; j < n; ++j)
            if (j != i) {
              const auto it = ex[i][j].moved.find(var);
              values &= it == ex[i][j].moved.end() ? 0 : it->second;
            }
          own[i][var] = values;
        }
      }
      // With two members, or values that are not each one member's own, every value a member's swaps move.
      bool separable = n >= 3;
      for (std::size_t i = 0; i < n && separable; ++i)
        for (std::size_t j = i + 1; j < n && separable; ++j)
          for (const auto& [var, values] : ex[i][j].moved) {
            const std::uint64_t mine = own[i].count(var) != 0 ? own[i].at(var) : 0;
            const std::uint64_t theirs = own[j].count(var) != 0 ? own[j].at(var) : 0;
            separable = separable && (mine | theirs) == values;
          }
      conditions.assign(n, MemberCondition{});
      std::vector<std::uint32_t> keep;
      for (std::size_t i = 0; i < n; ++i) {
        std::map<std::uint32_t, std::uint64_t> moved;
        for (std::size_t j = 0; j < n; ++j)
          if (j != i)
            for (const auto& [var, values] : ex[i][j].moved) moved[var] |= separable ? own[i][var] : values;
        conditions[i].moved_values.assign(moved.begin(), moved.end());
        std::vector<std::uint32_t>& breakers = conditions[i].breakers;
        for (std::size_t j = 0; j < n; ++j)
          if (j != i)
            for (const std::uint32_t op : pairs_[ex[i][j].pair].breakers)
              if (touches(op, objects[i])) breakers.push_back(op);
        std::sort(breakers.begin(), breakers.end());
        breakers.erase(std::unique(breakers.begin(), breakers.end()), breakers.end());
        bool guarded = true;
        for (const std::uint32_t op : breakers) {
          bool can_die = false;
          for (const Condition& c : task_.span(task_.operators[op].precondition))
            can_die = can_die || (c.equal && !reachable_[c.var].empty() && row_vars.count(c.var) == 0);
          guarded = guarded && can_die;
        }
        if (guarded) keep.push_back(static_cast<std::uint32_t>(i));
      }
      if (keep.size() == n) break;
      changed = true;
      keep_members(keep);
      row_vars.clear();
      for (const std::vector<std::uint32_t>& row : rows) row_vars.insert(row.begin(), row.end());
    }
    if (objects.size() < 2) continue;
    bool apart = true;  // a shared variable in a row would move with the sorting
    for (const MemberCondition& condition : conditions)
      for (const auto& [var, values] : condition.moved_values) apart = apart && row_vars.count(var) == 0;
    if (!apart) continue;

    Clique clique;
    clique.objects = objects;
    clique.width = static_cast<std::uint32_t>(rows.front().size());
    for (const std::vector<std::uint32_t>& row : rows) clique.vars.insert(clique.vars.end(), row.begin(), row.end());
    for (MemberCondition& condition : conditions)
      group_breakers(condition.breakers, condition.guards, [&](std::uint32_t var) { return row_vars.count(var) == 0; });
    clique.conditions = std::move(conditions);
    clique.first_hint = num_member_hints_;
    num_member_hints_ += static_cast<std::uint32_t>(objects.size());
    placed.insert(objects.begin(), objects.end());
    used_vars.insert(row_vars.begin(), row_vars.end());
    cliques_.push_back(std::move(clique));
  }
  // A pair inside a guarded clique is left to the clique's sorting, unless its swap may also move a shared
  // variable's value (a tray at one of two rooms), which the sorting leaves alone: unless, that is, each value it
  // moves is a precondition of one of its breakers (the storage's next tank: the swap is then no symmetry).
  std::vector<Pair> rest;
  for (Pair& pair : pairs_) {
    bool covered = placed.count(pair.a) != 0 && placed.count(pair.b) != 0 &&
                   std::find_if(cliques_.begin(), cliques_.end(), [&](const Clique& clique) {
                     return std::binary_search(clique.objects.begin(), clique.objects.end(), pair.a) &&
                            std::binary_search(clique.objects.begin(), clique.objects.end(), pair.b);
                   }) != cliques_.end();
    if (covered && guarded_exchange(pair, object_vars, a_vars, b_vars, shared))
      for (const auto& [var, values] : shared)
        for (std::uint32_t x = 0; x < 64 && covered; ++x) {
          if (((values >> x) & 1U) == 0) continue;
          bool required = false;
          for (const std::uint32_t op : pair.breakers)
            for (const Condition& c : task_.span(task_.operators[op].precondition))
              required = required || (c.equal && c.var == var && c.value == x);
          covered = required;
        }
    if (!covered) rest.push_back(std::move(pair));
  }
  pairs_.swap(rest);
}

}  // namespace artiplan::search::detail
