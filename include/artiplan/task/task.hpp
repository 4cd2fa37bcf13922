#pragma once
// The grounded planning task: the read-only interface between grounding and search.
//
// Facts and operators have dense integer ids. Each fact belongs to exactly one finite-domain variable
// (a mutex group: at most one of its facts holds in any reachable state); a fact in no group forms a
// binary variable of its own. Storage is flat (one array per kind of id list) so that a task with
// millions of conditional effects stays compact and cheap to walk; accessors hand out spans.

#include <cstdint>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

namespace artiplan::task {

using FactId = std::uint32_t;
using OperatorId = std::uint32_t;
using EffectId = std::uint32_t;
using VariableId = std::uint32_t;
using AxiomId = std::uint32_t;
using ValueMapId = std::uint32_t;

/// A fact that must hold (positive) or must not hold (negative).
struct Literal {
  FactId fact = 0;
  bool positive = true;
  friend bool operator==(const Literal&, const Literal&) = default;
};

/// A finite-domain variable: value i means facts[i] holds (and no other fact of the group). When
/// `has_none_value`, the extra value facts.size() means that none of the group's facts holds.
struct Variable {
  std::string name;
  std::vector<FactId> facts;
  bool has_none_value = true;
  bool derived = false;  ///< values computed by axioms, never set by operators

  [[nodiscard]] std::uint32_t domain_size() const {
    return static_cast<std::uint32_t>(facts.size()) + (has_none_value ? 1U : 0U);
  }
  [[nodiscard]] std::uint32_t none_value() const { return static_cast<std::uint32_t>(facts.size()); }
};

struct FactInfo {
  std::string name;  ///< printable, e.g. "(angle-joint d90 j1)"
  VariableId variable = 0;
  std::uint32_t value = 0;  ///< index in the variable's fact list
  bool derived = false;
};

/// A conditional effect: when every condition literal holds in the state *before* the operator, its adds
/// and deletes take effect (deletes first, then adds: an atom both added and deleted stays true).
struct ConditionalEffectView {
  std::span<const Literal> condition;
  std::span<const FactId> add;
  std::span<const FactId> del;
  OperatorId owner = 0;
};

/// "Whatever value a the variable has before the operator, it has value to[a] after" (to = Task::value_map(map),
/// one entry per value of the variable, the none value mapped to itself). It is the compact form of one
/// conditional effect per value a with to[a] != a: "when fact(a): delete fact(a), add fact(to[a])". The
/// operator's effect list (OperatorView::first_effect..) also holds those conditional effects, numbered after
/// the operator's explicit ones, so a reader that ignores value maps sees exactly the same task.
struct ValueMapEffect {
  VariableId variable = 0;
  ValueMapId map = 0;
  friend bool operator==(const ValueMapEffect&, const ValueMapEffect&) = default;
};

struct OperatorView {
  std::string_view name;                   ///< the action's name
  std::span<const std::string> arguments;  ///< the objects it was grounded with
  std::span<const Literal> precondition;
  std::span<const FactId> add;    ///< unconditional adds
  std::span<const FactId> del;    ///< unconditional deletes
  EffectId first_effect = 0;      ///< conditional effects are first_effect .. first_effect+num_effects-1
  std::uint32_t num_effects = 0;  ///< explicit ones first, then the expansion of value_maps
  std::uint32_t num_explicit_effects = 0;
  /// The value maps of the operator; operators that move the same variables the same way share one list.
  std::span<const ValueMapEffect> value_maps;
  std::int64_t cost = 1;
};

/// A fact as the ground atom it stands for: the predicate and its objects (empty for facts made in code).
struct AtomView {
  std::string_view predicate;
  std::span<const std::string> arguments;
};

/// A ground axiom `head <- body`. Axioms are stratified: every layer is evaluated to a fixpoint before the
/// next, and a negative body literal over a derived fact only refers to a lower layer.

struct AxiomView {
  std::span<const Literal> body;
  FactId head = 0;
  std::uint32_t layer = 0;
};

class TaskBuilder;

class Task {
 public:
  // --- sizes
  [[nodiscard]] std::size_t num_facts() const { return facts_.size(); }
  [[nodiscard]] std::size_t num_variables() const { return variables_.size(); }
  [[nodiscard]] std::size_t num_operators() const { return operators_.size(); }
  /// Every conditional effect, the expansion of value maps included.
  [[nodiscard]] std::size_t num_conditional_effects() const { return num_effect_ids_; }
  /// Conditional effects stored as such (not expanded from a value map).
  [[nodiscard]] std::size_t num_explicit_effects() const { return effects_.size(); }
  /// Distinct value maps (tables) and the (variable, map) entries over all operators.
  [[nodiscard]] std::size_t num_value_maps() const { return value_maps_.size(); }
  [[nodiscard]] std::size_t num_value_map_effects() const { return num_value_map_effects_; }
  /// Distinct lists of value-map entries, and their entries (what the task stores).
  [[nodiscard]] std::size_t num_value_map_lists() const { return num_value_map_lists_; }
  [[nodiscard]] std::size_t num_stored_value_map_effects() const { return value_map_effects_.size(); }
  /// Bytes of the task's arrays (names and strings included): its memory, roughly.
  [[nodiscard]] std::size_t memory_bytes() const;
  [[nodiscard]] std::size_t num_axioms() const { return axioms_.size(); }
  [[nodiscard]] std::uint32_t num_axiom_layers() const { return num_axiom_layers_; }

  // --- facts and variables
  [[nodiscard]] const FactInfo& fact(FactId id) const { return facts_[id]; }
  [[nodiscard]] const Variable& variable(VariableId id) const { return variables_[id]; }
  /// The ground atom of a fact, typed: callers match predicates and objects, never parse fact names.
  [[nodiscard]] AtomView atom(FactId id) const;
  [[nodiscard]] std::span<const Variable> variables() const { return variables_; }

  // --- operators, effects, axioms
  [[nodiscard]] OperatorView op(OperatorId id) const;
  /// A conditional effect; ids past an operator's explicit effects are expanded from its value maps on the fly.
  [[nodiscard]] ConditionalEffectView effect(EffectId id) const;
  /// The table of a value map: new value by old value.
  [[nodiscard]] std::span<const std::uint32_t> value_map(ValueMapId id) const;
  [[nodiscard]] AxiomView axiom(AxiomId id) const;
  /// "(name arg1 arg2 ...)", the IPC plan format of one step.
  [[nodiscard]] std::string operator_label(OperatorId id) const;

  // --- initial state and goal
  [[nodiscard]] std::span<const FactId> initial_facts() const {
    return initial_;
  }  ///< non-derived facts true initially
  [[nodiscard]] std::span<const Literal> goal() const { return goal_; }
  /// Replaces the initial state (for replanning on the same task): the non-derived facts that hold. Throws
  /// std::invalid_argument for a fact out of range, a derived fact, or two facts of one variable.
  void replace_initial(std::vector<FactId> true_facts);

  // --- what the task uses (engines check these against what they support)
  [[nodiscard]] bool has_conditional_effects() const { return num_effect_ids_ != 0; }
  [[nodiscard]] bool has_axioms() const { return !axioms_.empty(); }
  [[nodiscard]] bool has_action_costs() const { return has_action_costs_; }  ///< a metric over total-cost
  [[nodiscard]] bool has_negative_conditions() const { return has_negative_conditions_; }

  /// Name of the domain and problem it came from (for messages).
  [[nodiscard]] const std::string& domain_name() const { return domain_name_; }
  [[nodiscard]] const std::string& problem_name() const { return problem_name_; }

 private:
  friend class TaskBuilder;
  struct OperatorRecord {
    std::uint32_t name;  // index into names_
    std::uint32_t args_begin, args_end;
    std::uint32_t pre_begin, pre_end;
    std::uint32_t add_begin, add_end;
    std::uint32_t del_begin, del_end;
    EffectId first_effect;         // numbered by finish()
    std::uint32_t explicit_begin;  // into effects_
    std::uint32_t num_explicit;
    std::uint32_t maps_begin, maps_end;  // into value_map_effects_
    std::int64_t cost;
  };
  struct ValueMapRecord {
    std::uint32_t table_begin, size;           // into value_map_tables_
    std::uint32_t changed_begin, changed_end;  // into value_map_changed_: the values a with to[a] != a
  };
  struct EffectRecord {
    std::uint32_t cond_begin, cond_end;
    std::uint32_t add_begin, add_end;
    std::uint32_t del_begin, del_end;
    OperatorId owner;
  };
  struct AxiomRecord {
    std::uint32_t body_begin, body_end;
    FactId head;
    std::uint32_t layer;
  };

  std::vector<FactInfo> facts_;
  struct AtomRecord {
    std::uint32_t predicate;  // index into names_
    std::uint32_t args_begin, args_end;
  };
  std::vector<AtomRecord> atoms_;  // one per fact
  std::vector<Variable> variables_;
  std::vector<std::string> names_;      // action and predicate names, de-duplicated
  std::vector<std::string> arguments_;  // operator arguments, flat
  std::vector<Literal> literals_;       // preconditions, effect conditions, axiom bodies, flat
  std::vector<FactId> fact_lists_;      // adds and deletes, flat
  std::vector<OperatorRecord> operators_;
  std::vector<EffectRecord> effects_;
  std::vector<AxiomRecord> axioms_;
  std::vector<ValueMapRecord> value_maps_;
  std::vector<std::uint32_t> value_map_tables_;
  std::vector<std::uint32_t> value_map_changed_;
  std::vector<ValueMapEffect> value_map_effects_;
  std::vector<std::uint32_t>
      value_map_prefix_;                 // per entry of value_map_effects_ (and one past): changed values before
  std::vector<Literal> fact_literals_;   // the positive literal of each fact (conditions of expanded effects)
  std::vector<EffectId> effect_starts_;  // per operator: first_effect (for finding an effect's owner)
  std::size_t num_effect_ids_ = 0;
  std::size_t num_value_map_effects_ = 0;
  std::size_t num_value_map_lists_ = 0;
  std::vector<FactId> initial_;
  std::vector<Literal> goal_;
  std::uint32_t num_axiom_layers_ = 0;
  bool has_action_costs_ = false;
  bool has_negative_conditions_ = false;
  std::string domain_name_;
  std::string problem_name_;
};

/// Builds a Task: add facts, group them into variables, then add operators (with their conditional effects),
/// axioms, the initial state and the goal. `finish()` checks ids and fills the fact→variable map; a fact that
/// was not put in any variable becomes a binary variable of its own.
class TaskBuilder {
 public:
  /// Capacity hints (a builder that knows the task's size avoids regrowing its arrays); optional.
  void reserve(std::size_t facts, std::size_t operators, std::size_t operator_arguments, std::size_t literals,
               std::size_t fact_list_entries);

  FactId add_fact(std::string name, bool derived = false);
  /// A fact with its ground atom (see Task::atom); `name` is the printable form.
  FactId add_fact(std::string name, std::string_view predicate, std::span<const std::string> arguments,
                  bool derived = false);
  /// Declares a mutex group as a variable; each fact may be in at most one variable.
  VariableId add_variable(std::string name, std::vector<FactId> facts, bool has_none_value);

  OperatorId begin_operator(std::string_view name, std::vector<std::string> arguments, std::int64_t cost);
  void add_precondition(Literal literal);
  void add_effect(FactId fact, bool is_add);
  /// A conditional effect of the operator begun last.
  void add_conditional_effect(std::span<const Literal> condition, std::span<const FactId> add,
                              std::span<const FactId> del);
  /// A value map (new value by old value, one entry per value of the variables it will be used with); equal
  /// tables get one id.
  ValueMapId add_value_map(std::span<const std::uint32_t> to);
  /// The value maps of the operator begun last (once per operator); an equal list is stored once.
  void set_value_maps(std::span<const ValueMapEffect> entries);

  void add_axiom(FactId head, std::span<const Literal> body, std::uint32_t layer);
  void set_initial(std::vector<FactId> true_facts);
  void set_goal(std::vector<Literal> goal);
  void set_action_costs(bool uses_costs);
  void set_names(std::string domain, std::string problem);

  [[nodiscard]] std::size_t num_facts() const { return task_.facts_.size(); }
  [[nodiscard]] const std::string& fact_name(FactId id) const { return task_.facts_[id].name; }

  /// Throws std::logic_error on an inconsistent task (ids out of range, a fact in two variables...).
  Task finish();

 private:
  Task task_;
  std::uint32_t intern_name(std::string_view name);
  std::vector<std::string_view> name_index_;  // for de-duplicating action and predicate names (linear; few names)
  struct VectorHash {
    std::size_t operator()(const std::vector<std::uint32_t>& v) const noexcept;
  };
  std::unordered_map<std::vector<std::uint32_t>, ValueMapId, VectorHash> map_index_;
  std::unordered_map<std::vector<std::uint32_t>, std::uint32_t, VectorHash> list_index_;  // -> begin of the list
  bool open_operator_ = false;
};

}  // namespace artiplan::task
