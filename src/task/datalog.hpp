#pragma once
// A small Datalog engine for relaxed reachability: rules `heads <- body atoms, filters` over interned
// atoms, evaluated semi-naively (every atom, when it leaves the queue, is joined against the atoms known
// before it, through hash indexes on the bound argument positions). The same join plans enumerate the
// bindings of effect conditions when operators are instantiated.

#include <cstdint>
#include <functional>
#include <unordered_map>
#include <vector>

#include "task/atom_table.hpp"
#include "task/lifted.hpp"

namespace artiplan::task::detail {

struct RuleAtom {
  std::uint32_t predicate = 0;
  std::vector<Term> args;
};

/// A test on bound variables: equal / not equal terms, or "this (static) atom is not in the table".
struct Filter {
  enum class Kind : std::uint8_t { equal, not_equal, absent };
  Kind kind = Kind::equal;
  Term a = 0;
  Term b = 0;
  RuleAtom atom;  // for absent
};

struct Rule {
  std::vector<RuleAtom> heads;
  std::vector<RuleAtom> body;
  std::vector<Filter> filters;
  std::uint32_t num_variables = 0;
};

/// How to match one body atom: compare `bound` positions, bind `binds`, check `repeats`, run `filters`.
struct JoinStep {
  std::uint32_t atom = 0;    // index in the body
  std::uint32_t index = 0;   // the engine's index for (predicate, bound positions)
  std::vector<std::pair<std::uint8_t, Term>> bound;
  std::vector<std::pair<std::uint8_t, std::uint32_t>> binds;
  std::vector<std::pair<std::uint8_t, std::uint32_t>> repeats;
  std::vector<std::uint32_t> filters;
  /// Type atoms whose variable this step binds, checked by a membership test instead of a join.
  std::vector<std::pair<std::uint32_t, Term>> members;
};

struct JoinPlan {
  std::vector<std::uint32_t> initial_filters;  // on pre-bound variables only
  std::vector<std::pair<std::uint32_t, Term>> initial_members;
  JoinStep trigger;                            // for fixpoint plans: matches the new atom
  bool has_trigger = false;
  std::vector<JoinStep> steps;
};

class Datalog {
 public:
  explicit Datalog(AtomTable& table) : table_(table) {}

  /// Rules must be added before run(). Returns the rule's id.
  std::uint32_t add_rule(Rule rule);
  /// Inserts `facts` and evaluates every rule to the fixpoint. `stop` (may be empty) is asked every 1024 atoms;
  /// once it returns true, run() throws task::TimeLimitError.
  void run(const std::function<bool()>& stop = {});
  /// Adds an atom before run() (initial facts).
  void add_fact(std::uint32_t predicate, const std::uint32_t* args) { table_.insert(predicate, args); }

  /// A plan enumerating the bindings of `body` + `filters` when variables with prebound[v] are bound.
  JoinPlan plan(const std::vector<RuleAtom>& body, const std::vector<Filter>& filters,
                const std::vector<bool>& prebound, int trigger = -1);

  /// Calls `found(binding)` for every extension of `binding` satisfying the plan (after run()).
  template <typename Found>
  void enumerate(const JoinPlan& plan, const std::vector<RuleAtom>& body, const std::vector<Filter>& filters,
                 std::uint32_t* binding, Found&& found) const {
    for (std::uint32_t f : plan.initial_filters)
      if (!passes(filters[f], binding)) return;
    if (!members_ok(plan.initial_members, binding)) return;
    join(plan, body, filters, 0, binding, found);
  }

  /// Atoms of a predicate that have left the queue (all of them after run()).
  [[nodiscard]] const std::vector<std::uint32_t>& atoms_of(std::uint32_t predicate) const {
    static const std::vector<std::uint32_t> none;
    return predicate < known_.size() ? known_[predicate] : none;
  }
  [[nodiscard]] const AtomTable& table() const { return table_; }
  /// Predicates joined last when other atoms can bind their variables (type predicates).
  void set_low_priority(std::uint32_t predicate) {
    if (low_priority_.size() <= predicate) low_priority_.resize(predicate + 1, false);
    low_priority_[predicate] = true;
  }
  /// Declares `object` a member of the unary type predicate (which must also be low priority).
  void add_type_member(std::uint32_t predicate, std::uint32_t object) {
    if (members_.size() <= predicate) members_.resize(predicate + 1);
    if (members_[predicate].size() <= object) members_[predicate].resize(object + 1, 0);
    members_[predicate][object] = 1;
  }

 private:
  /// Atoms of one predicate by the values at `positions`: an open-addressing table from the key (a hash
  /// of the values; collisions only merge buckets, matches are verified) to a bucket of atom ids.
  struct Index {
    std::uint32_t predicate = 0;
    std::vector<std::uint8_t> positions;
    std::vector<std::uint64_t> keys;
    std::vector<std::uint32_t> slots;  // bucket + 1; 0 is empty
    std::vector<std::vector<std::uint32_t>> buckets;

    static std::size_t spread(std::uint64_t key) { return static_cast<std::size_t>(key ^ (key >> 29) ^ (key >> 47)); }
    [[nodiscard]] const std::vector<std::uint32_t>* find(std::uint64_t key) const {
      if (slots.empty()) return nullptr;
      const std::size_t mask = slots.size() - 1;
      for (std::size_t s = spread(key) & mask;; s = (s + 1) & mask) {
        if (slots[s] == 0) return nullptr;
        if (keys[s] == key) return &buckets[slots[s] - 1];
      }
    }
    std::vector<std::uint32_t>& get(std::uint64_t key) {
      if ((buckets.size() + 1) * 2 > slots.size()) grow();
      const std::size_t mask = slots.size() - 1;
      std::size_t s = spread(key) & mask;
      for (; slots[s] != 0; s = (s + 1) & mask)
        if (keys[s] == key) return buckets[slots[s] - 1];
      keys[s] = key;
      buckets.emplace_back();
      slots[s] = static_cast<std::uint32_t>(buckets.size());
      return buckets.back();
    }
    void grow() {
      const std::size_t size = slots.empty() ? 16 : slots.size() * 2;
      std::vector<std::uint64_t> old_keys = std::move(keys);
      std::vector<std::uint32_t> old_slots = std::move(slots);
      keys.assign(size, 0);
      slots.assign(size, 0);
      for (std::size_t i = 0; i < old_slots.size(); ++i) {
        if (old_slots[i] == 0) continue;
        std::size_t s = spread(old_keys[i]) & (size - 1);
        while (slots[s] != 0) s = (s + 1) & (size - 1);
        keys[s] = old_keys[i];
        slots[s] = old_slots[i];
      }
    }
  };
  struct Trigger {
    std::uint32_t rule;
    JoinPlan plan;
  };

  std::uint32_t index_for(std::uint32_t predicate, const std::vector<std::uint8_t>& positions);
  static std::uint64_t key_of(const Index& index, const std::uint32_t* args);
  void insert_into_indexes(std::uint32_t atom);
  void fire(const Rule& rule, const std::uint32_t* binding);

  static std::uint32_t value(Term t, const std::uint32_t* binding) {
    return is_constant(t) ? object_of(t) : binding[t];
  }
  bool passes(const Filter& f, const std::uint32_t* binding) const;
  bool members_ok(const std::vector<std::pair<std::uint32_t, Term>>& members, const std::uint32_t* binding) const {
    for (const auto& [predicate, term] : members) {
      const std::uint32_t v = value(term, binding);
      const std::vector<std::uint8_t>& m = members_[predicate];
      if (v >= m.size() || m[v] == 0) return false;
    }
    return true;
  }

  static bool match(const JoinStep& step, const std::uint32_t* args, std::uint32_t* binding) {
    for (const auto& [pos, term] : step.bound)
      if (args[pos] != value(term, binding)) return false;
    for (const auto& [pos, var] : step.binds) binding[var] = args[pos];
    for (const auto& [pos, var] : step.repeats)
      if (args[pos] != binding[var]) return false;
    return true;
  }

  template <typename Found>
  void join(const JoinPlan& plan, const std::vector<RuleAtom>& body, const std::vector<Filter>& filters,
            std::size_t depth, std::uint32_t* binding, Found& found) const {
    if (depth == plan.steps.size()) {
      found(static_cast<const std::uint32_t*>(binding));
      return;
    }
    const JoinStep& step = plan.steps[depth];
    const Index& index = indexes_[step.index];
    std::uint64_t key = 0x84222325cbf29ce4ULL;
    for (const auto& [pos, term] : step.bound) key = (key ^ value(term, binding)) * 0x100000001b3ULL;
    const std::vector<std::uint32_t>* bucket = index.find(key);
    if (bucket == nullptr) return;
    for (std::size_t i = 0; i < bucket->size(); ++i) {
      if (!match(step, table_.args((*bucket)[i]), binding)) continue;
      if (!members_ok(step.members, binding)) continue;
      bool ok = true;
      for (std::uint32_t f : step.filters)
        if (!passes(filters[f], binding)) {
          ok = false;
          break;
        }
      if (ok) join(plan, body, filters, depth + 1, binding, found);
    }
  }

  AtomTable& table_;
  std::vector<Rule> rules_;
  std::vector<std::vector<Trigger>> triggers_;          // by predicate
  std::vector<std::vector<std::uint32_t>> pred_indexes_;  // by predicate
  std::vector<Index> indexes_;
  std::vector<std::vector<std::uint32_t>> known_;        // by predicate
  std::vector<std::uint32_t> scratch_;
  std::vector<std::uint32_t> head_args_;
  std::vector<bool> low_priority_;
  std::vector<std::vector<std::uint8_t>> members_;  // by type predicate: object -> member
  std::size_t next_ = 0;                                  // queue position in the table
};

}  // namespace artiplan::task::detail
