#include "search/junk_objects.hpp"

#include <algorithm>
#include <map>
#include <unordered_map>

namespace artiplan::search::detail {

namespace {

// A change an operator makes: var from `from` (its precondition value, or "none" without one) to `to`.
struct Change {
  std::uint32_t var = 0, from = 0, to = 0;
  auto operator<=>(const Change&) const = default;
};

// The changes of an operator without conditional effects, sorted; false when they cannot be told (conditional
// effects, or a variable without a "none" value changed without a precondition on it).
bool changes_of(const CompiledTask& task, std::uint32_t op, std::vector<Change>& changes) {
  changes.clear();
  const CompiledOperator& o = task.operators[op];
  if (!o.satisfiable || !o.effects.empty() || !o.shifts.empty()) return false;
  std::map<std::uint32_t, std::uint32_t> before, after;  // required values; values after the step
  for (const Condition& c : task.span(o.precondition))
    if (c.equal) before[c.var] = c.value;
  for (const Assignment& a : task.atom_span(o.del)) {
    const auto required = before.find(a.var);
    const bool held = required == before.end() || required->second == a.value;  // else the delete does nothing
    if (held && task.none_value[a.var] < task.domain_size[a.var]) after.emplace(a.var, task.none_value[a.var]);
  }
  for (const Assignment& a : task.atom_span(o.add)) after[a.var] = a.value;
  for (const auto& [var, to] : after) {
    const auto required = before.find(var);
    if (required == before.end() && task.none_value[var] >= task.domain_size[var]) return false;
    const std::uint32_t from = required != before.end() ? required->second : task.none_value[var];
    if (from != to) changes.push_back({var, from, to});
  }
  return true;
}

std::vector<std::uint32_t> key_of(const std::vector<Change>& changes, bool inverse) {
  std::vector<Change> sorted = changes;
  if (inverse)
    for (Change& c : sorted) std::swap(c.from, c.to);
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::uint32_t> key;
  for (const Change& c : sorted) key.insert(key.end(), {c.var, c.from, c.to});
  return key;
}

}  // namespace

JunkObjects::JunkObjects(const CompiledTask& task, const std::vector<std::string>& objects,
                         const std::vector<std::vector<std::uint32_t>>& operators_naming) {
  const task::Task& t = task.task;
  if (t.has_axioms() || objects.empty()) return;
  std::unordered_map<std::string, std::uint32_t> index;
  const auto num_watched = static_cast<std::uint32_t>(objects.size());
  for (std::uint32_t j = 0; j < num_watched; ++j) index.emplace(objects[j], j);
  const auto num_vars = static_cast<std::uint32_t>(task.domain_size.size());

  // The watched objects each fact names; each variable's (any of its facts'); the goal's.
  std::vector<std::vector<std::uint32_t>> fact_watched(t.num_facts());
  for (task::FactId f = 0; f < t.num_facts(); ++f)
    for (const std::string& argument : t.atom(f).arguments)
      if (const auto it = index.find(argument); it != index.end()) fact_watched[f].push_back(it->second);
  std::vector<std::vector<std::uint32_t>> var_watched(num_vars);
  std::vector<std::vector<std::string>> var_objects(num_vars);  // every object the variable's facts name
  for (std::uint32_t v = 0; v < num_vars; ++v) {
    for (task::FactId f : t.variable(v).facts) {
      var_watched[v].insert(var_watched[v].end(), fact_watched[f].begin(), fact_watched[f].end());
      for (const std::string& argument : t.atom(f).arguments) var_objects[v].push_back(argument);
    }
    std::sort(var_watched[v].begin(), var_watched[v].end());
    var_watched[v].erase(std::unique(var_watched[v].begin(), var_watched[v].end()), var_watched[v].end());
    std::sort(var_objects[v].begin(), var_objects[v].end());
    var_objects[v].erase(std::unique(var_objects[v].begin(), var_objects[v].end()), var_objects[v].end());
  }
  auto names = [&](std::uint32_t v, std::uint32_t j) {
    return std::binary_search(var_watched[v].begin(), var_watched[v].end(), j);
  };
  std::vector<std::uint8_t> goal_named(num_watched, 0);
  for (const Condition& c : task.goal)
    for (std::uint32_t j : var_watched[c.var]) goal_named[j] = 1;

  // Every operator's changes, and which change sets some operator has.
  const auto num_ops = static_cast<std::uint32_t>(task.operators.size());
  std::vector<std::vector<Change>> changes(num_ops);
  std::vector<std::uint8_t> known(num_ops, 0);
  std::map<std::vector<std::uint32_t>, std::uint32_t> count_by_key;
  for (std::uint32_t op = 0; op < num_ops; ++op) {
    known[op] = changes_of(task, op, changes[op]) ? 1 : 0;
    if (known[op] != 0) ++count_by_key[key_of(changes[op], false)];
  }

  auto fact_of = [&](std::uint32_t var, std::uint32_t value) { return task.atom_fact[task.atom_offset[var] + value]; };
  for (std::uint32_t j = 0; j < num_watched; ++j) {
    if (goal_named[j] != 0 || operators_naming[j].empty()) continue;
    Watched watched;
    for (std::uint32_t op : operators_naming[j]) {
      watched.all.push_back(op);
      // An inverse other than the operator itself (one changing nothing is its own).
      if (known[op] == 0 || changes[op].empty() || count_by_key.count(key_of(changes[op], true)) == 0) {
        watched.lasting.push_back(op);
        continue;
      }
      std::vector<std::string> side_objects;
      for (const Change& c : changes[op])
        if (!names(c.var, j))
          side_objects.insert(side_objects.end(), var_objects[c.var].begin(), var_objects[c.var].end());
      if (side_objects.empty()) continue;
      watched.sided.push_back(op);
      std::sort(side_objects.begin(), side_objects.end());
      bool binding = false;
      for (const Change& c : changes[op]) {
        if (c.to == task.none_value[c.var] || !names(c.var, j)) continue;
        const task::FactId f = fact_of(c.var, c.to);
        if (f == CompiledTask::no_fact) continue;
        for (const std::string& argument : t.atom(f).arguments)
          binding = binding || std::binary_search(side_objects.begin(), side_objects.end(), argument);
      }
      if (binding) watched.binding.push_back(op);
    }
    has_binding_moves_ = has_binding_moves_ || !watched.binding.empty();
    objects_.push_back(std::move(watched));
  }
}

void JunkObjects::prune(const std::vector<std::uint8_t>& live, std::vector<std::uint32_t>& pruned,
                        std::vector<std::uint8_t>& is_pruned) const {
  auto any_live = [&](const std::vector<std::uint32_t>& ops) {
    return std::any_of(ops.begin(), ops.end(), [&](std::uint32_t op) { return live[op] != 0; });
  };
  for (const Watched& object : objects_) {
    if (any_live(object.lasting)) continue;
    for (const std::uint32_t op : any_live(object.sided) ? object.binding : object.all)
      if (is_pruned[op] == 0) {
        is_pruned[op] = 1;
        pruned.push_back(op);
      }
  }
}

}  // namespace artiplan::search::detail
