// Grounding by relaxed reachability: the lifted task becomes Datalog rules (action applicability,
// projections of it onto each effect's variables, effect atoms, axioms), the fixpoint gives every
// reachable atom and action binding, and the operators and axioms are then instantiated from it with
// static facts evaluated away.

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "artiplan/task/grounder.hpp"
#include "task/datalog.hpp"
#include "task/ground_task.hpp"
#include "task/hash_index.hpp"

namespace artiplan::task::detail {
namespace {

[[noreturn]] void fail(const pddl::Location& where, const std::string& message) {
  pddl::Diagnostics d;
  d.error(where, message);
  throw pddl::PddlError(std::move(d));
}

constexpr std::uint32_t static_true = UINT32_MAX;       // atom status: holds in every state
constexpr std::uint32_t always_false = UINT32_MAX - 1;  // atom status: never holds (a dead derived atom)

bool literal_less(const Literal& a, const Literal& b) {
  return a.fact != b.fact ? a.fact < b.fact : a.positive < b.positive;
}

template <typename T, typename Less>
void sort_unique(std::vector<T>& v, std::size_t begin, Less less) {
  std::sort(v.begin() + static_cast<std::ptrdiff_t>(begin), v.end(), less);
  v.erase(std::unique(v.begin() + static_cast<std::ptrdiff_t>(begin), v.end()), v.end());
}

std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
  return (h ^ (v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2)));
}

/// Assigns each derived predicate its stratum; throws when negation goes through a cycle.
std::vector<std::uint32_t> stratify(const LiftedTask& lifted) {
  std::vector<std::uint32_t> stratum(lifted.predicates.size(), 0);
  std::size_t num_derived = 0;
  for (const Predicate& p : lifted.predicates) num_derived += p.kind == PredicateKind::derived ? 1 : 0;
  for (std::size_t round = 0;; ++round) {
    bool changed = false;
    for (const LiftedAxiom& axiom : lifted.axioms) {
      for (const LiftedLiteral& l : axiom.body) {
        if (lifted.predicates[l.atom.predicate].kind != PredicateKind::derived) continue;
        const std::uint32_t need = stratum[l.atom.predicate] + (l.positive ? 0U : 1U);
        if (stratum[axiom.head] < need) {
          stratum[axiom.head] = need;
          changed = true;
          if (need > num_derived) {
            fail(axiom.location, "the derived predicates are not stratifiable: '" + lifted.predicates[axiom.head].name +
                                     "' depends on the negation of '" + lifted.predicates[l.atom.predicate].name +
                                     "' through a cycle");
          }
        }
      }
    }
    if (!changed) break;
  }
  return stratum;
}

class Instantiator {
 public:
  Instantiator(const LiftedTask& lifted, AtomTable& table, const InstantiateOptions& options)
      : lifted_(lifted), table_(table), options_(options), datalog_(table) {}

  GroundTask run() {
    const std::vector<std::uint32_t> strata = stratify(lifted_);
    register_predicates();
    for (const LiftedAtom& a : lifted_.init)
      if (lifted_.predicates[a.predicate].kind == PredicateKind::type)
        datalog_.add_type_member(a.predicate, object_of(a.args[0]));
    build_rules();
    for (const LiftedAtom& a : lifted_.init) {
      std::vector<std::uint32_t> args;
      for (Term t : a.args) args.push_back(object_of(t));
      datalog_.add_fact(a.predicate, args.data());
    }
    datalog_.run(options_.stop);
    check_stop();
    classify_atoms();
    ground_axioms(strata);
    check_stop();
    ground_operators();
    ground_initial_and_goal();
    return std::move(out_);
  }

 private:
  struct EffectPlan {
    std::vector<RuleAtom> body;
    std::vector<Filter> filters;
    JoinPlan plan;
    std::vector<std::uint32_t> dynamic_literals;  // condition literals over fluent/derived atoms
    bool shift = false;                           // has the shape of a value shift (is_shift)
    std::vector<Term> used;  // for a shift: the action variables it reads, which its instances depend on
    // A split shift (split_shift): the families come from the key join, each family's map from the value join.
    bool split = false;
    std::vector<Term> family_terms;  // the source atom's arguments outside the shifted positions
    std::vector<Term> family_vars;   // the variables among them
    std::vector<RuleAtom> key_body, value_body;
    std::vector<Filter> key_filters, value_filters;
    JoinPlan key_plan, value_plan;
  };
  struct ActionPlans {
    std::vector<bool> prebound;
    std::vector<EffectPlan> effects;
  };
  struct TempEffect {
    std::uint32_t cond_begin, cond_end, add_begin, add_end, del_begin, del_end;
    std::uint64_t hash;
  };

  void check_stop() const {
    if (options_.stop && options_.stop()) throw TimeLimitError();
  }

  // ---- rules --------------------------------------------------------------------------------------------
  void register_predicates() {
    for (const Predicate& p : lifted_.predicates) {
      const std::uint32_t id = table_.add_predicate(p.arity);
      if (p.kind == PredicateKind::type) {
        datalog_.set_low_priority(id);
        if (p.name == "type:object") object_type_ = id;
      }
    }
  }

  /// Body atoms and filters of a condition, as the delete relaxation sees it: negative literals over
  /// fluent and derived atoms are assumed satisfiable, static ones are tested exactly.
  void add_condition(const std::vector<LiftedLiteral>& literals, std::vector<RuleAtom>& body,
                     std::vector<Filter>& filters) const {
    for (const LiftedLiteral& l : literals) {
      const PredicateKind kind = lifted_.predicates[l.atom.predicate].kind;
      if (kind == PredicateKind::equality) {
        Filter f;
        f.kind = l.positive ? Filter::Kind::equal : Filter::Kind::not_equal;
        f.a = l.atom.args[0];
        f.b = l.atom.args[1];
        filters.push_back(std::move(f));
      } else if (l.positive) {
        body.push_back(RuleAtom{l.atom.predicate, l.atom.args});
      } else if (kind == PredicateKind::fixed) {
        Filter f;
        f.kind = Filter::Kind::absent;
        f.atom = RuleAtom{l.atom.predicate, l.atom.args};
        filters.push_back(std::move(f));
      }
    }
  }

  /// Type atoms for variables [begin, end): `object` is left out when another atom binds the variable.
  void add_types(const std::vector<PredicateId>& types, std::uint32_t begin, std::uint32_t end,
                 std::vector<RuleAtom>& body) const {
    const std::size_t original = body.size();
    for (std::uint32_t v = begin; v < end; ++v) {
      if (types[v] == object_type_) {
        bool bound = false;
        for (std::size_t i = 0; i < original && !bound; ++i)
          for (Term t : body[i].args) bound = bound || t == static_cast<Term>(v);
        if (bound) continue;
      }
      body.push_back(RuleAtom{types[v], {static_cast<Term>(v)}});
    }
  }

  /// Whether the effect reads "for every binding, when p(..x..) holds: delete it, add p(..y..)" where p(..x..)
  /// is its only fluent condition and x, y are effect variables in the positions where the two atoms differ
  /// (y nowhere else in p(..x..)). Its ground instances are then a map on the facts of p (GroundTask::FactMap),
  /// whatever the static conditions that relate x and y.
  [[nodiscard]] bool is_shift(const LiftedEffect& e) const {
    if (e.variables.empty() || e.add.size() != 1 || e.del.size() != 1) return false;
    const LiftedLiteral* fluent = nullptr;
    for (const LiftedLiteral& l : e.condition) {
      if (!is_dynamic(l.atom.predicate)) continue;
      if (fluent != nullptr || !l.positive || lifted_.predicates[l.atom.predicate].kind != PredicateKind::fluent)
        return false;
      fluent = &l;
    }
    if (fluent == nullptr) return false;
    const LiftedAtom& from = fluent->atom;
    const LiftedAtom& to = e.add[0];
    if (!(e.del[0] == from) || to.predicate != from.predicate) return false;
    auto effect_variable = [&](Term t) {
      return !is_constant(t) &&
             std::find(e.variables.begin(), e.variables.end(), static_cast<std::uint32_t>(t)) != e.variables.end();
    };
    bool differs = false;
    for (std::size_t i = 0; i < from.args.size(); ++i) {
      if (from.args[i] == to.args[i]) continue;
      if (!effect_variable(from.args[i]) || !effect_variable(to.args[i])) return false;
      if (std::find(from.args.begin(), from.args.end(), to.args[i]) != from.args.end()) return false;
      differs = true;
    }
    return differs;
  }

  /// Splits a shift's condition into the literals without its shifted variables (which pick the families
  /// of atoms it shifts) and those with them, when the latter read nothing but the shifted variables and
  /// the family's arguments: then each family's map is grounded once, whichever bindings reach it.
  void split_shift(const LiftedAction& action, const LiftedEffect& e, EffectPlan& plan) const {
    const LiftedAtom& from = e.del[0];
    const LiftedAtom& to = e.add[0];
    std::vector<Term> shifted;
    for (std::size_t i = 0; i < from.args.size(); ++i) {
      if (from.args[i] != to.args[i]) {
        shifted.push_back(from.args[i]);
        shifted.push_back(to.args[i]);
      } else {
        plan.family_terms.push_back(from.args[i]);
        if (!is_constant(from.args[i]) &&
            std::find(plan.family_vars.begin(), plan.family_vars.end(), from.args[i]) == plan.family_vars.end())
          plan.family_vars.push_back(from.args[i]);
      }
    }
    auto in = [](const std::vector<Term>& v, Term t) { return std::find(v.begin(), v.end(), t) != v.end(); };
    std::vector<LiftedLiteral> key, value;
    for (const LiftedLiteral& l : e.condition) {
      bool reads_shifted = false, reads_other = false;
      for (Term t : l.atom.args) {
        if (is_constant(t)) continue;
        reads_shifted = reads_shifted || in(shifted, t);
        reads_other = reads_other || (!in(shifted, t) && !in(plan.family_vars, t));
      }
      if (reads_shifted && reads_other) return;
      (reads_shifted ? value : key).push_back(l);
    }
    add_condition(key, plan.key_body, plan.key_filters);
    add_condition(value, plan.value_body, plan.value_filters);
    auto add_variable_types = [&](std::vector<RuleAtom>& body, bool shifted_vars) {
      const std::size_t condition_atoms = body.size();
      for (std::uint32_t v : e.variables) {
        if (in(shifted, static_cast<Term>(v)) != shifted_vars) continue;
        bool bound = false;
        if (action.variable_types[v] == object_type_)
          for (std::size_t a = 0; a < condition_atoms && !bound; ++a)
            for (Term t : body[a].args) bound = bound || t == static_cast<Term>(v);
        if (!bound) body.push_back(RuleAtom{action.variable_types[v], {static_cast<Term>(v)}});
      }
    };
    add_variable_types(plan.key_body, false);
    add_variable_types(plan.value_body, true);
    plan.split = true;
  }

  /// Literals over static predicates and equality are decided by the joins; these are not.
  [[nodiscard]] bool is_dynamic(PredicateId p) const {
    const PredicateKind kind = lifted_.predicates[p].kind;
    return kind == PredicateKind::fluent || kind == PredicateKind::derived;
  }

  static void used_action_variables(const LiftedEffect& e, std::uint32_t num_bound, std::vector<Term>& out) {
    auto visit = [&](const LiftedAtom& a) {
      for (Term t : a.args)
        if (!is_constant(t) && static_cast<std::uint32_t>(t) < num_bound &&
            std::find(out.begin(), out.end(), t) == out.end())
          out.push_back(t);
    };
    for (const LiftedLiteral& l : e.condition) visit(l.atom);
    for (const LiftedAtom& a : e.add) visit(a);
    for (const LiftedAtom& a : e.del) visit(a);
    std::sort(out.begin(), out.end());
  }

  void build_rules() {
    for (std::uint32_t i = 0; i < lifted_.actions.size(); ++i) {
      const LiftedAction& action = lifted_.actions[i];
      const auto num_vars = static_cast<std::uint32_t>(action.variable_types.size());
      Rule rule;
      rule.num_variables = num_vars;
      add_condition(action.precondition, rule.body, rule.filters);
      add_types(action.variable_types, 0, action.num_bound, rule.body);
      RuleAtom applicable{table_.add_predicate(action.num_bound), {}};
      for (std::uint32_t v = 0; v < action.num_bound; ++v) applicable.args.push_back(static_cast<Term>(v));
      action_predicate_.push_back(applicable.predicate);
      rule.heads.push_back(applicable);

      // Each effect joins against the projection of the binding onto the variables it uses, so that
      // bindings differing elsewhere are not joined again.
      std::vector<std::pair<std::vector<Term>, std::uint32_t>> projections;
      ActionPlans plans;
      for (const LiftedEffect& e : action.effects) {
        EffectPlan plan;
        add_condition(e.condition, plan.body, plan.filters);
        for (std::uint32_t k = 0; k < e.condition.size(); ++k)
          if (is_dynamic(e.condition[k].atom.predicate)) plan.dynamic_literals.push_back(k);
        const std::uint32_t condition_atoms = static_cast<std::uint32_t>(plan.body.size());
        for (std::uint32_t v : e.variables) {
          bool bound = false;
          if (action.variable_types[v] == object_type_)
            for (std::uint32_t a = 0; a < condition_atoms && !bound; ++a)
              for (Term t : plan.body[a].args) bound = bound || t == static_cast<Term>(v);
          if (!bound) plan.body.push_back(RuleAtom{action.variable_types[v], {static_cast<Term>(v)}});
        }
        std::vector<bool> prebound(num_vars, false);
        for (std::uint32_t v = 0; v < action.num_bound; ++v) prebound[v] = true;
        if (options_.value_maps && is_shift(e)) {
          plan.shift = true;
          used_action_variables(e, action.num_bound, plan.used);
          split_shift(action, e, plan);
        }
        plans.effects.push_back(std::move(plan));
        plans.prebound = prebound;

        if (e.add.empty()) continue;
        std::vector<Term> used;
        used_action_variables(e, action.num_bound, used);
        std::uint32_t projection = UINT32_MAX;
        for (const auto& [vars, predicate] : projections)
          if (vars == used) projection = predicate;
        if (projection == UINT32_MAX) {
          projection = table_.add_predicate(static_cast<std::uint32_t>(used.size()));
          projections.emplace_back(used, projection);
          rule.heads.push_back(RuleAtom{projection, used});
        }
        if (const EffectPlan& p = plans.effects.back(); p.split) {
          // Reachability in two joins, as the map is grounded: the families the binding reaches, then each
          // family's shifted atoms (instead of one join over both).
          const RuleAtom family{table_.add_predicate(static_cast<std::uint32_t>(p.family_vars.size())), p.family_vars};
          Rule families;
          families.num_variables = num_vars;
          families.body.push_back(RuleAtom{projection, used});
          families.body.insert(families.body.end(), p.key_body.begin(), p.key_body.end());
          families.filters = p.key_filters;
          families.heads.push_back(family);
          effect_rules_.push_back(std::move(families));
          Rule shifted;
          shifted.num_variables = num_vars;
          shifted.body.push_back(family);
          shifted.body.insert(shifted.body.end(), p.value_body.begin(), p.value_body.end());
          shifted.filters = p.value_filters;
          shifted.heads.push_back(RuleAtom{e.add[0].predicate, e.add[0].args});
          effect_rules_.push_back(std::move(shifted));
          continue;
        }
        Rule effect_rule;
        effect_rule.num_variables = num_vars;
        effect_rule.body.push_back(RuleAtom{projection, used});
        add_condition(e.condition, effect_rule.body, effect_rule.filters);
        const EffectPlan& p = plans.effects.back();
        for (std::size_t a = condition_atoms; a < p.body.size(); ++a) effect_rule.body.push_back(p.body[a]);
        for (const LiftedAtom& a : e.add) effect_rule.heads.push_back(RuleAtom{a.predicate, a.args});
        effect_rules_.push_back(std::move(effect_rule));
      }
      action_plans_.push_back(std::move(plans));
      datalog_.add_rule(std::move(rule));
    }
    for (Rule& r : effect_rules_) datalog_.add_rule(std::move(r));
    effect_rules_.clear();

    for (const LiftedAxiom& axiom : lifted_.axioms) {
      const auto num_vars = static_cast<std::uint32_t>(axiom.variable_types.size());
      Rule rule;
      rule.num_variables = num_vars;
      add_condition(axiom.body, rule.body, rule.filters);
      add_types(axiom.variable_types, 0, num_vars, rule.body);
      RuleAtom instance{table_.add_predicate(num_vars), {}};
      for (std::uint32_t v = 0; v < num_vars; ++v) instance.args.push_back(static_cast<Term>(v));
      axiom_predicate_.push_back(instance.predicate);
      rule.heads.push_back(instance);
      RuleAtom head{axiom.head, {}};
      for (std::uint32_t v = 0; v < axiom.arity; ++v) head.args.push_back(static_cast<Term>(v));
      rule.heads.push_back(head);
      datalog_.add_rule(std::move(rule));
    }
    // Effect plans are made after every rule exists (plans create the indexes they need).
    for (ActionPlans& plans : action_plans_)
      for (EffectPlan& p : plans.effects) {
        p.plan = datalog_.plan(p.body, p.filters, plans.prebound);
        if (!p.split) continue;
        p.key_plan = datalog_.plan(p.key_body, p.key_filters, plans.prebound);
        std::vector<bool> family_bound(plans.prebound.size(), false);
        for (Term t : p.family_vars) family_bound[static_cast<std::size_t>(t)] = true;
        p.value_plan = datalog_.plan(p.value_body, p.value_filters, family_bound);
      }
  }

  // ---- atoms -> facts ---------------------------------------------------------------------------------
  void classify_atoms() {
    status_.assign(table_.size(), always_false);
    for (std::uint32_t atom = 0; atom < table_.size(); ++atom) {
      const std::uint32_t p = table_.predicate(atom);
      if (p >= lifted_.predicates.size()) continue;  // internal
      switch (lifted_.predicates[p].kind) {
        case PredicateKind::fluent:
          ++out_.relaxed_reachable_facts;
          status_[atom] = static_cast<std::uint32_t>(out_.fact_atom.size());
          out_.fact_atom.push_back(atom);
          out_.fact_derived.push_back(false);
          break;
        case PredicateKind::fixed:
          ++out_.relaxed_reachable_facts;
          ++out_.static_facts;
          status_[atom] = static_true;
          break;
        case PredicateKind::type:
          status_[atom] = static_true;
          break;
        case PredicateKind::derived:
          ++out_.relaxed_reachable_facts;
          status_[atom] = always_false;  // decided by ground_axioms
          break;
        default:
          break;
      }
    }
  }

  enum class Truth { fact, holds, fails };

  /// Evaluates a literal under `binding`; for Truth::fact, `atom` is the atom that decides it.
  Truth evaluate(const LiftedLiteral& l, const std::uint32_t* binding, std::uint32_t& atom) {
    const std::vector<Term>& args = l.atom.args;
    if (l.atom.predicate == lifted_.equality) {
      const bool equal = value(args[0], binding) == value(args[1], binding);
      return equal == l.positive ? Truth::holds : Truth::fails;
    }
    if (scratch_.size() < args.size()) scratch_.resize(args.size());
    for (std::size_t i = 0; i < args.size(); ++i) scratch_[i] = value(args[i], binding);
    atom = table_.find(l.atom.predicate, scratch_.data());
    if (atom == AtomTable::npos) return l.positive ? Truth::fails : Truth::holds;
    const std::uint32_t s = status_[atom];
    if (s == static_true) return l.positive ? Truth::holds : Truth::fails;
    if (s == always_false && lifted_.predicates[l.atom.predicate].kind != PredicateKind::derived)
      return l.positive ? Truth::fails : Truth::holds;
    if (s == always_false && derived_decided_) return l.positive ? Truth::fails : Truth::holds;
    return Truth::fact;
  }

  static std::uint32_t value(Term t, const std::uint32_t* binding) {
    return is_constant(t) ? object_of(t) : binding[t];
  }

  std::uint32_t find_atom(const LiftedAtom& a, const std::uint32_t* binding) {
    if (scratch_.size() < a.args.size()) scratch_.resize(a.args.size());
    for (std::size_t i = 0; i < a.args.size(); ++i) scratch_[i] = value(a.args[i], binding);
    return table_.find(a.predicate, scratch_.data());
  }

  // ---- axioms -----------------------------------------------------------------------------------------
  struct AtomAxiom {
    std::uint32_t head_atom;
    std::uint32_t layer;
    std::vector<std::pair<std::uint32_t, bool>> body;  // (atom, positive) over fluent or derived atoms
    bool alive = true;
  };

  void ground_axioms(const std::vector<std::uint32_t>& strata) {
    std::vector<std::uint32_t> used_strata;
    for (const LiftedAxiom& a : lifted_.axioms) used_strata.push_back(strata[a.head]);
    sort_unique(used_strata, 0, std::less<>());
    std::vector<AtomAxiom> axioms;
    for (std::uint32_t k = 0; k < lifted_.axioms.size(); ++k) {
      const LiftedAxiom& lifted = lifted_.axioms[k];
      const auto layer = static_cast<std::uint32_t>(
          std::lower_bound(used_strata.begin(), used_strata.end(), strata[lifted.head]) - used_strata.begin());
      for (std::uint32_t instance : datalog_.atoms_of(axiom_predicate_[k])) {
        const std::uint32_t* binding = table_.args(instance);
        std::vector<std::uint32_t> bound(binding, binding + lifted.variable_types.size());
        AtomAxiom axiom;
        axiom.layer = layer;
        axiom.head_atom = find_atom(LiftedAtom{lifted.head, head_args(lifted.arity)}, bound.data());
        bool ok = true;
        for (const LiftedLiteral& l : lifted.body) {
          std::uint32_t atom = 0;
          const Truth t = evaluate(l, bound.data(), atom);
          if (t == Truth::fails) ok = false;
          if (t == Truth::fact) axiom.body.emplace_back(atom, l.positive);
          if (!ok) break;
        }
        if (ok) axioms.push_back(std::move(axiom));
      }
    }
    // Derived atoms that hold in every state (an axiom with an empty body) or in none (no axiom left).
    constexpr std::uint8_t open = 0, always = 1, never = 2;
    std::unordered_map<std::uint32_t, std::uint8_t> state;
    for (const AtomAxiom& a : axioms) state.emplace(a.head_atom, open);
    auto state_of = [&](std::uint32_t atom) -> std::uint8_t {
      if (lifted_.predicates[table_.predicate(atom)].kind != PredicateKind::derived) return open;
      auto it = state.find(atom);
      return it == state.end() ? never : it->second;
    };
    for (bool changed = true; changed;) {
      changed = false;
      std::unordered_map<std::uint32_t, std::uint32_t> alive_count;
      for (AtomAxiom& a : axioms) {
        if (!a.alive) continue;
        if (state_of(a.head_atom) == always) {
          a.alive = false;
          continue;
        }
        std::size_t kept = 0;
        for (const auto& [atom, positive] : a.body) {
          const std::uint8_t s = state_of(atom);
          if ((s == always && !positive) || (s == never && positive)) {
            a.alive = false;
            break;
          }
          if (s == open) a.body[kept++] = {atom, positive};
        }
        if (!a.alive) {
          changed = true;
          continue;
        }
        a.body.resize(kept);
        if (a.body.empty()) {
          state[a.head_atom] = always;
          a.alive = false;
          changed = true;
          continue;
        }
        ++alive_count[a.head_atom];
      }
      for (auto& [atom, s] : state) {
        if (s == open && alive_count.find(atom) == alive_count.end()) {
          s = never;
          changed = true;
        }
      }
    }
    for (const auto& [atom, s] : state) {
      if (s == always) {
        status_[atom] = static_true;
        ++out_.static_facts;
      }
    }
    // Surviving derived atoms become derived facts, in atom order (deterministic).
    std::vector<std::uint32_t> derived_atoms;
    for (const auto& [atom, s] : state)
      if (s == open) derived_atoms.push_back(atom);
    std::sort(derived_atoms.begin(), derived_atoms.end());
    for (std::uint32_t atom : derived_atoms) {
      status_[atom] = static_cast<std::uint32_t>(out_.fact_atom.size());
      out_.fact_atom.push_back(atom);
      out_.fact_derived.push_back(true);
    }
    derived_decided_ = true;
    for (const AtomAxiom& a : axioms) {
      if (!a.alive) continue;
      GroundTask::Axiom g{};
      g.body_begin = static_cast<std::uint32_t>(out_.literals.size());
      for (const auto& [atom, positive] : a.body) out_.literals.push_back(Literal{status_[atom], positive});
      std::sort(out_.literals.begin() + g.body_begin, out_.literals.end(), literal_less);
      g.body_end = static_cast<std::uint32_t>(out_.literals.size());
      g.head = status_[a.head_atom];
      g.layer = a.layer;
      out_.num_layers = std::max(out_.num_layers, a.layer + 1);
      out_.axioms.push_back(g);
    }
  }

  static std::vector<Term> head_args(std::uint32_t arity) {
    std::vector<Term> args;
    for (std::uint32_t v = 0; v < arity; ++v) args.push_back(static_cast<Term>(v));
    return args;
  }

  // ---- operators ----------------------------------------------------------------------------------------
  std::int64_t evaluate_cost(const LiftedAction& action, const std::uint32_t* binding) {
    if (!lifted_.use_costs) return 1;
    double cost = action.cost.constant;
    for (const FunctionTerm& term : action.cost.terms) {
      std::vector<std::uint32_t> key{term.function};
      for (Term t : term.args) key.push_back(value(t, binding));
      auto it = lifted_.function_values.find(key);
      if (it == lifted_.function_values.end()) {
        std::string name = "(" + lifted_.function_names[term.function];
        for (std::size_t i = 1; i < key.size(); ++i) name += " " + lifted_.objects[key[i]];
        fail(term.location,
             "the cost " + name + ") of action '" + action.name + "' has no value in the problem's :init");
      }
      cost += it->second;
    }
    if (cost < 0 || std::floor(cost) != cost || cost > 9.0e18)
      fail(action.cost.location,
           "action '" + action.name + "' has cost " + std::to_string(cost) + "; costs must be non-negative integers");
    return static_cast<std::int64_t>(cost);
  }

  void ground_operators() {
    std::vector<std::uint32_t> binding;
    for (std::uint32_t i = 0; i < lifted_.actions.size(); ++i) {
      const LiftedAction& action = lifted_.actions[i];
      ActionPlans& plans = action_plans_[i];
      binding.assign(action.variable_types.size() + 1, 0);
      binding_size_ = binding.size();
      std::uint32_t count = 0;
      // Operators in the order of their bindings, not of the fixpoint's discovery (which depends on how the
      // rules were split): the same task whatever the join plans.
      std::vector<std::uint32_t> instances = datalog_.atoms_of(action_predicate_[i]);
      std::sort(instances.begin(), instances.end(), [&](std::uint32_t a, std::uint32_t b) {
        return std::lexicographical_compare(table_.args(a), table_.args(a) + action.num_bound, table_.args(b),
                                            table_.args(b) + action.num_bound);
      });
      for (std::uint32_t instance : instances) {
        if (++count % 64 == 0) check_stop();  // an operator may have hundreds of conditional effects
        const std::uint32_t* args = table_.args(instance);
        std::copy(args, args + action.num_bound, binding.begin());
        build_operator(i, instance, action, plans, binding.data());
      }
    }
  }

  void build_operator(std::uint32_t action_id, std::uint32_t instance, const LiftedAction& action, ActionPlans& plans,
                      std::uint32_t* binding) {
    pre_.clear();
    uadd_.clear();
    udel_.clear();
    tlits_.clear();
    tfacts_.clear();
    teffects_.clear();
    for (const LiftedLiteral& l : action.precondition) {
      if (!is_dynamic(l.atom.predicate)) continue;
      std::uint32_t atom = 0;
      const Truth t = evaluate(l, binding, atom);
      if (t == Truth::fails) return drop();
      if (t == Truth::fact) pre_.push_back(Literal{status_[atom], l.positive});
    }
    sort_unique(pre_, 0, literal_less);
    for (std::size_t k = 1; k < pre_.size(); ++k)
      if (pre_[k].fact == pre_[k - 1].fact) return drop();  // p and not p

    op_maps_.clear();
    for (std::size_t e = 0; e < action.effects.size(); ++e) {
      const LiftedEffect& effect = action.effects[e];
      const EffectPlan& plan = plans.effects[e];
      if (plan.shift && add_shift(action_id, static_cast<std::uint32_t>(e), effect, plan, binding)) continue;
      auto found = [&](const std::uint32_t* b) { add_effect_instance(effect, plan, b); };
      datalog_.enumerate(plan.plan, plan.body, plan.filters, binding, found);
    }
    finish_operator(action_id, instance, evaluate_cost(action, binding));
  }

  void drop() { ++out_.pruned_operators; }

  /// The fact maps of a shift effect under `binding` into op_maps_, grounded once per binding of the action
  /// variables it reads. False when its instances do not form maps (two targets for one fact, a target that
  /// is no fact): then it is instantiated effect by effect.
  bool add_shift(std::uint32_t action_id, std::uint32_t e, const LiftedEffect& effect, const EffectPlan& plan,
                 std::uint32_t* binding) {
    shift_key_.assign({action_id, e});
    for (Term t : plan.used) shift_key_.push_back(binding[t]);
    auto [it, fresh] = shift_cache_.try_emplace(shift_key_, 0);
    if (fresh) it->second = ground_shift(effect, plan, binding);
    const std::int64_t list = it->second;
    if (list < 0) return false;
    const std::vector<std::uint32_t>& maps = shift_lists_[static_cast<std::size_t>(list)];
    op_maps_.insert(op_maps_.end(), maps.begin(), maps.end());
    return true;
  }

  /// Calls `visit(from_atom, to_atom)` for every instance of the shift effect's (deleted, added) atom pair that
  /// the join enumerates, skipping instances whose deleted atom never holds or that re-add the deleted fact.
  /// Returns false, and stops visiting, when an added atom cannot hold: then the effect is no map.
  template <typename Visit>
  bool for_each_shift_pair(const LiftedEffect& effect, const JoinPlan& join, const std::vector<RuleAtom>& body,
                           const std::vector<Filter>& filters, std::uint32_t* binding, Visit&& visit) {
    const LiftedAtom& from = effect.del[0];
    const LiftedAtom& to = effect.add[0];
    bool ok = true;
    auto found = [&](const std::uint32_t* b) {
      if (!ok) return;
      const std::uint32_t from_atom = find_atom(from, b);
      if (from_atom == AtomTable::npos || status_[from_atom] >= always_false) return;  // never holds
      const std::uint32_t to_atom = find_atom(to, b);
      if (to_atom == AtomTable::npos || status_[to_atom] >= always_false) {
        ok = false;
        return;
      }
      if (from_atom != to_atom) visit(from_atom, to_atom);
    };
    datalog_.enumerate(join, body, filters, binding, found);
    return ok;
  }

  /// Index into shift_lists_ of the effect's fact maps, or -1 when they are not maps.
  std::int64_t ground_shift(const LiftedEffect& effect, const EffectPlan& plan, std::uint32_t* binding) {
    if (plan.split) return ground_split_shift(effect, plan, binding);
    const LiftedAtom& from = effect.del[0];
    const LiftedAtom& to = effect.add[0];
    // (family of the source atom, source fact, target fact); the family is the source's other arguments
    std::vector<std::pair<std::vector<std::uint32_t>, std::pair<FactId, FactId>>> instances;
    const bool ok = for_each_shift_pair(
        effect, plan.plan, plan.body, plan.filters, binding, [&](std::uint32_t from_atom, std::uint32_t to_atom) {
          std::vector<std::uint32_t> family;
          const std::uint32_t* args = table_.args(from_atom);
          for (std::size_t i = 0; i < from.args.size(); ++i)
            if (from.args[i] == to.args[i]) family.push_back(args[i]);
          instances.push_back({std::move(family), {status_[from_atom], status_[to_atom]}});
        });
    if (!ok) return -1;
    std::sort(instances.begin(), instances.end());
    instances.erase(std::unique(instances.begin(), instances.end()), instances.end());
    std::vector<std::uint32_t> maps;
    std::vector<std::pair<FactId, FactId>> pairs;
    for (std::size_t k = 0; k < instances.size();) {
      pairs.clear();
      std::size_t end = k;
      for (; end < instances.size() && instances[end].first == instances[k].first; ++end) {
        if (!pairs.empty() && pairs.back().first == instances[end].second.first) return -1;  // two targets
        pairs.push_back(instances[end].second);
      }
      maps.push_back(intern_fact_map(pairs));
      k = end;
    }
    std::sort(maps.begin(), maps.end());
    shift_lists_.push_back(std::move(maps));
    return static_cast<std::int64_t>(shift_lists_.size() - 1);
  }

  /// ground_shift for a split shift: the families the binding reaches, each family's map grounded once.
  std::int64_t ground_split_shift(const LiftedEffect& effect, const EffectPlan& plan, std::uint32_t* binding) {
    std::vector<std::uint32_t> maps;
    bool ok = true;
    std::vector<std::uint32_t> key;
    std::vector<std::uint32_t> inner;
    auto family = [&](const std::uint32_t* b) {
      if (!ok) return;
      key.clear();
      for (Term t : plan.family_terms) key.push_back(value(t, b));
      auto [it, fresh] = family_maps_[&plan].try_emplace(key, 0);
      if (fresh) {
        inner.assign(b, b + binding_size_);
        it->second = ground_family(effect, plan, inner.data());
      }
      if (it->second == -1) ok = false;
      if (it->second >= 0) maps.push_back(static_cast<std::uint32_t>(it->second));
    };
    datalog_.enumerate(plan.key_plan, plan.key_body, plan.key_filters, binding, family);
    if (!ok) return -1;
    std::sort(maps.begin(), maps.end());
    maps.erase(std::unique(maps.begin(), maps.end()), maps.end());
    shift_lists_.push_back(std::move(maps));
    return static_cast<std::int64_t>(shift_lists_.size() - 1);
  }

  /// The fact map of one family (its arguments bound in `binding`): its id, -2 when empty, -1 when the
  /// pairs are no map.
  std::int64_t ground_family(const LiftedEffect& effect, const EffectPlan& plan, std::uint32_t* binding) {
    std::vector<std::pair<FactId, FactId>> pairs;
    const bool ok = for_each_shift_pair(effect, plan.value_plan, plan.value_body, plan.value_filters, binding,
                                        [&](std::uint32_t from_atom, std::uint32_t to_atom) {
                                          pairs.emplace_back(status_[from_atom], status_[to_atom]);
                                        });
    if (!ok) return -1;
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    for (std::size_t k = 1; k < pairs.size(); ++k)
      if (pairs[k].first == pairs[k - 1].first) return -1;  // two targets
    if (pairs.empty()) return -2;
    return intern_fact_map(pairs);
  }

  std::uint32_t intern_fact_map(const std::vector<std::pair<FactId, FactId>>& pairs) {
    std::vector<std::uint32_t> key;
    key.reserve(pairs.size() * 2);
    for (const auto& [a, b] : pairs) key.insert(key.end(), {a, b});
    auto [it, fresh] = fact_map_ids_.try_emplace(std::move(key), static_cast<std::uint32_t>(out_.fact_maps.size()));
    if (fresh) {
      GroundTask::FactMap m{};
      m.pairs_begin = static_cast<std::uint32_t>(out_.map_pairs.size());
      out_.map_pairs.insert(out_.map_pairs.end(), pairs.begin(), pairs.end());
      m.pairs_end = static_cast<std::uint32_t>(out_.map_pairs.size());
      out_.fact_maps.push_back(m);
    }
    return it->second;
  }

  /// The operator's fact maps as a range of map_lists, equal lists stored once.
  std::pair<std::uint32_t, std::uint32_t> intern_map_list() {
    if (op_maps_.empty()) return {0, 0};
    auto [it, fresh] = map_list_ranges_.try_emplace(op_maps_, static_cast<std::uint32_t>(out_.map_lists.size()));
    if (fresh) out_.map_lists.insert(out_.map_lists.end(), op_maps_.begin(), op_maps_.end());
    return {it->second, it->second + static_cast<std::uint32_t>(op_maps_.size())};
  }

  /// Whether a fact map of the operator being built deletes f (its source facts).
  bool map_deletes(FactId f) const {
    for (std::uint32_t m : op_maps_)
      for (std::uint32_t k = out_.fact_maps[m].pairs_begin; k < out_.fact_maps[m].pairs_end; ++k)
        if (out_.map_pairs[k].first == f) return true;
    return false;
  }

  bool in_precondition(Literal l) const { return std::binary_search(pre_.begin(), pre_.end(), l, literal_less); }

  void add_effect_instance(const LiftedEffect& effect, const EffectPlan& plan, const std::uint32_t* binding) {
    TempEffect t{};
    t.cond_begin = static_cast<std::uint32_t>(tlits_.size());
    for (std::uint32_t k : plan.dynamic_literals) {
      const LiftedLiteral& l = effect.condition[k];
      std::uint32_t atom = 0;
      const Truth truth = evaluate(l, binding, atom);
      if (truth == Truth::fails) return tlits_.resize(t.cond_begin);
      if (truth != Truth::fact) continue;
      const Literal literal{status_[atom], l.positive};
      if (in_precondition(literal)) continue;  // guaranteed by the precondition
      if (in_precondition(Literal{literal.fact, !literal.positive})) return tlits_.resize(t.cond_begin);
      tlits_.push_back(literal);
    }
    t.cond_end = static_cast<std::uint32_t>(tlits_.size());
    t.add_begin = static_cast<std::uint32_t>(tfacts_.size());
    for (const LiftedAtom& a : effect.add) {
      const std::uint32_t atom = find_atom(a, binding);
      if (atom != AtomTable::npos && status_[atom] < always_false) tfacts_.push_back(status_[atom]);
    }
    t.add_end = t.del_begin = static_cast<std::uint32_t>(tfacts_.size());
    for (const LiftedAtom& a : effect.del) {
      const std::uint32_t atom = find_atom(a, binding);
      if (atom != AtomTable::npos && status_[atom] < always_false) tfacts_.push_back(status_[atom]);
    }
    t.del_end = static_cast<std::uint32_t>(tfacts_.size());
    if (t.cond_begin == t.cond_end) {  // unconditional after simplification
      uadd_.insert(uadd_.end(), tfacts_.begin() + t.add_begin, tfacts_.begin() + t.add_end);
      udel_.insert(udel_.end(), tfacts_.begin() + t.del_begin, tfacts_.begin() + t.del_end);
      tfacts_.resize(t.add_begin);
      return;
    }
    teffects_.push_back(t);
  }

  /// Simplifies and canonicalises the operator in the scratch buffers, then appends it unless it does
  /// nothing or (with merging on) duplicates an earlier operator of the same action.
  void finish_operator(std::uint32_t action_id, std::uint32_t instance, std::int64_t cost) {
    std::sort(uadd_.begin(), uadd_.end());
    uadd_.erase(std::unique(uadd_.begin(), uadd_.end()), uadd_.end());
    std::sort(op_maps_.begin(), op_maps_.end());
    op_maps_.erase(std::unique(op_maps_.begin(), op_maps_.end()), op_maps_.end());
    std::sort(udel_.begin(), udel_.end());
    udel_.erase(std::unique(udel_.begin(), udel_.end()), udel_.end());
    auto added = [this](FactId f) { return std::binary_search(uadd_.begin(), uadd_.end(), f); };
    // deletes then adds: an unconditionally added fact stays true, whatever deletes it
    std::erase_if(udel_, added);
    std::erase_if(udel_, [this](FactId f) { return in_precondition(Literal{f, false}); });

    // Conditional effects: canonical order inside, then sorted and de-duplicated as a whole.
    effect_lits_.clear();
    effect_facts_.clear();
    canonical_.clear();
    for (const TempEffect& t : teffects_) {
      TempEffect c{};
      c.cond_begin = static_cast<std::uint32_t>(effect_lits_.size());
      effect_lits_.insert(effect_lits_.end(), tlits_.begin() + t.cond_begin, tlits_.begin() + t.cond_end);
      sort_unique(effect_lits_, c.cond_begin, literal_less);
      bool contradictory = false;
      for (std::size_t k = c.cond_begin + 1; k < effect_lits_.size(); ++k)
        contradictory = contradictory || effect_lits_[k].fact == effect_lits_[k - 1].fact;
      c.cond_end = static_cast<std::uint32_t>(effect_lits_.size());
      c.add_begin = static_cast<std::uint32_t>(effect_facts_.size());
      for (std::uint32_t k = t.add_begin; k < t.add_end; ++k)
        if (!added(tfacts_[k])) effect_facts_.push_back(tfacts_[k]);
      sort_unique(effect_facts_, c.add_begin, std::less<>());
      c.add_end = c.del_begin = static_cast<std::uint32_t>(effect_facts_.size());
      for (std::uint32_t k = t.del_begin; k < t.del_end; ++k) {
        const FactId f = tfacts_[k];
        if (added(f) || in_precondition(Literal{f, false})) continue;
        if (std::binary_search(effect_facts_.begin() + c.add_begin, effect_facts_.begin() + c.add_end, f)) continue;
        effect_facts_.push_back(f);
      }
      sort_unique(effect_facts_, c.del_begin, std::less<>());
      c.del_end = static_cast<std::uint32_t>(effect_facts_.size());
      if (contradictory || (c.add_begin == c.add_end && c.del_begin == c.del_end)) {
        effect_lits_.resize(c.cond_begin);
        effect_facts_.resize(c.add_begin);
        continue;
      }
      c.hash = 0x5eed;
      for (std::uint32_t k = c.cond_begin; k < c.cond_end; ++k)
        c.hash = mix(c.hash, effect_lits_[k].fact * 2ULL + (effect_lits_[k].positive ? 1 : 0));
      c.hash = mix(c.hash, c.add_end - c.add_begin);
      for (std::uint32_t k = c.add_begin; k < c.del_end; ++k) c.hash = mix(c.hash, effect_facts_[k] + 1);
      canonical_.push_back(c);
    }
    auto range_less = [](auto& v, std::uint32_t ab, std::uint32_t ae, std::uint32_t bb, std::uint32_t be, auto less) {
      return std::lexicographical_compare(v.begin() + ab, v.begin() + ae, v.begin() + bb, v.begin() + be, less);
    };
    // canonical order: by hash first (cheap), by content only to break ties
    auto effect_less = [&](const TempEffect& a, const TempEffect& b) {
      if (a.hash != b.hash) return a.hash < b.hash;
      if (range_less(effect_lits_, a.cond_begin, a.cond_end, b.cond_begin, b.cond_end, literal_less)) return true;
      if (range_less(effect_lits_, b.cond_begin, b.cond_end, a.cond_begin, a.cond_end, literal_less)) return false;
      if (range_less(effect_facts_, a.add_begin, a.add_end, b.add_begin, b.add_end, std::less<>())) return true;
      if (range_less(effect_facts_, b.add_begin, b.add_end, a.add_begin, a.add_end, std::less<>())) return false;
      return range_less(effect_facts_, a.del_begin, a.del_end, b.del_begin, b.del_end, std::less<>());
    };
    auto effect_equal = [&](const TempEffect& a, const TempEffect& b) {
      return !effect_less(a, b) && !effect_less(b, a);
    };
    std::sort(canonical_.begin(), canonical_.end(), effect_less);
    canonical_.erase(std::unique(canonical_.begin(), canonical_.end(), effect_equal), canonical_.end());

    // An unconditional add of a precondition fact does nothing unless something may delete the fact.
    std::erase_if(uadd_, [&](FactId f) {
      if (!in_precondition(Literal{f, true})) return false;
      if (std::binary_search(udel_.begin(), udel_.end(), f)) return false;
      for (const TempEffect& c : canonical_)
        if (std::binary_search(effect_facts_.begin() + c.del_begin, effect_facts_.begin() + c.del_end, f)) return false;
      return !map_deletes(f);
    });
    if (uadd_.empty() && udel_.empty() && canonical_.empty() && op_maps_.empty()) return drop();
    const auto [maps_begin, maps_end] = intern_map_list();

    std::uint64_t hash = mix(0, static_cast<std::uint64_t>(cost));
    hash = mix(hash, action_name_id(action_id));
    for (const Literal& l : pre_) hash = mix(hash, l.fact * 2ULL + (l.positive ? 1 : 0));
    hash = mix(hash, 0xadd);
    for (FactId f : uadd_) hash = mix(hash, f);
    hash = mix(hash, 0xde1);
    for (FactId f : udel_) hash = mix(hash, f);
    for (const TempEffect& c : canonical_) hash = mix(hash, c.hash);
    hash = mix(hash, maps_begin * 2ULL + maps_end);
    if (options_.merge_duplicate_operators) {
      const bool duplicate = seen_operators_.find(hash, [&](std::uint32_t other) {
        return out_.operators[other].maps_begin == maps_begin && out_.operators[other].maps_end == maps_end &&
               equal_to_stored(other, action_id, cost);
      });
      if (duplicate) {
        ++out_.duplicate_operators;
        return;
      }
      seen_operators_.insert(hash, static_cast<std::uint32_t>(out_.operators.size()));
    }

    GroundTask::Operator op{};
    op.action = action_id;
    op.atom = instance;
    op.cost = cost;
    op.pre_begin = static_cast<std::uint32_t>(out_.literals.size());
    out_.literals.insert(out_.literals.end(), pre_.begin(), pre_.end());
    op.pre_end = static_cast<std::uint32_t>(out_.literals.size());
    op.add_begin = static_cast<std::uint32_t>(out_.lists.size());
    out_.lists.insert(out_.lists.end(), uadd_.begin(), uadd_.end());
    op.add_end = op.del_begin = static_cast<std::uint32_t>(out_.lists.size());
    out_.lists.insert(out_.lists.end(), udel_.begin(), udel_.end());
    op.del_end = static_cast<std::uint32_t>(out_.lists.size());
    op.effects_begin = static_cast<std::uint32_t>(out_.effects.size());
    for (const TempEffect& c : canonical_) {
      GroundTask::Effect e{};
      e.cond_begin = static_cast<std::uint32_t>(out_.literals.size());
      out_.literals.insert(out_.literals.end(), effect_lits_.begin() + c.cond_begin, effect_lits_.begin() + c.cond_end);
      e.cond_end = static_cast<std::uint32_t>(out_.literals.size());
      e.add_begin = static_cast<std::uint32_t>(out_.lists.size());
      out_.lists.insert(out_.lists.end(), effect_facts_.begin() + c.add_begin, effect_facts_.begin() + c.add_end);
      e.add_end = e.del_begin = static_cast<std::uint32_t>(out_.lists.size());
      out_.lists.insert(out_.lists.end(), effect_facts_.begin() + c.del_begin, effect_facts_.begin() + c.del_end);
      e.del_end = static_cast<std::uint32_t>(out_.lists.size());
      out_.effects.push_back(e);
    }
    op.effects_end = static_cast<std::uint32_t>(out_.effects.size());
    op.maps_begin = maps_begin;
    op.maps_end = maps_end;
    out_.operators.push_back(op);
  }

  std::uint64_t action_name_id(std::uint32_t action_id) {
    auto [it, inserted] = action_names_.try_emplace(lifted_.actions[action_id].name, action_names_.size());
    return it->second;
  }

  bool equal_to_stored(std::uint32_t other, std::uint32_t action_id, std::int64_t cost) const {
    const GroundTask::Operator& o = out_.operators[other];
    if (o.cost != cost || lifted_.actions[o.action].name != lifted_.actions[action_id].name) return false;
    auto same = [](auto first, auto last, const auto& v) {
      return static_cast<std::size_t>(last - first) == v.size() && std::equal(first, last, v.begin());
    };
    const auto lits = out_.literals.begin();
    const auto lists = out_.lists.begin();
    if (!same(lits + o.pre_begin, lits + o.pre_end, pre_)) return false;
    if (!same(lists + o.add_begin, lists + o.add_end, uadd_)) return false;
    if (!same(lists + o.del_begin, lists + o.del_end, udel_)) return false;
    if (o.effects_end - o.effects_begin != canonical_.size()) return false;
    for (std::size_t k = 0; k < canonical_.size(); ++k) {
      const GroundTask::Effect& e = out_.effects[o.effects_begin + k];
      const TempEffect& c = canonical_[k];
      if (!std::equal(lits + e.cond_begin, lits + e.cond_end, effect_lits_.begin() + c.cond_begin,
                      effect_lits_.begin() + c.cond_end))
        return false;
      if (!std::equal(lists + e.add_begin, lists + e.add_end, effect_facts_.begin() + c.add_begin,
                      effect_facts_.begin() + c.add_end))
        return false;
      if (!std::equal(lists + e.del_begin, lists + e.del_end, effect_facts_.begin() + c.del_begin,
                      effect_facts_.begin() + c.del_end))
        return false;
    }
    return true;
  }

  // ---- initial state and goal ---------------------------------------------------------------------------
  void ground_initial_and_goal() {
    for (const LiftedAtom& a : lifted_.init) {
      if (lifted_.predicates[a.predicate].kind != PredicateKind::fluent) continue;
      const std::uint32_t atom = find_atom(a, nullptr);
      if (atom != AtomTable::npos && status_[atom] < always_false) out_.initial.push_back(status_[atom]);
    }
    std::sort(out_.initial.begin(), out_.initial.end());
    out_.initial.erase(std::unique(out_.initial.begin(), out_.initial.end()), out_.initial.end());
    for (const LiftedLiteral& l : lifted_.goal) {
      std::uint32_t atom = 0;
      const Truth t = evaluate(l, nullptr, atom);
      if (t == Truth::fails) out_.goal_impossible = true;
      if (t == Truth::fact) out_.goal.push_back(Literal{status_[atom], l.positive});
    }
    sort_unique(out_.goal, 0, literal_less);
    for (std::size_t k = 1; k < out_.goal.size(); ++k)
      if (out_.goal[k].fact == out_.goal[k - 1].fact) out_.goal_impossible = true;
  }

  const LiftedTask& lifted_;
  AtomTable& table_;
  InstantiateOptions options_;
  Datalog datalog_;
  GroundTask out_;
  std::uint32_t object_type_ = UINT32_MAX;
  std::vector<std::uint32_t> action_predicate_;
  std::vector<std::uint32_t> axiom_predicate_;
  std::vector<ActionPlans> action_plans_;
  std::vector<Rule> effect_rules_;
  std::vector<std::uint32_t> status_;  // by atom: fact id, static_true or always_false
  bool derived_decided_ = false;
  std::vector<std::uint32_t> scratch_;
  std::unordered_map<std::string, std::uint64_t> action_names_;
  HashIndex seen_operators_;  // operator hash -> index into out_.operators
  // scratch buffers of the operator being built
  std::vector<Literal> pre_;
  std::vector<FactId> uadd_, udel_;
  std::vector<Literal> tlits_;
  std::vector<FactId> tfacts_;
  std::vector<TempEffect> teffects_;
  std::vector<Literal> effect_lits_;
  std::vector<FactId> effect_facts_;
  std::vector<TempEffect> canonical_;
  std::vector<std::uint32_t> op_maps_;  // fact maps of the operator being built
  // shift effects: (action, effect, values of the action variables read) -> index into shift_lists_, or -1
  std::unordered_map<std::vector<std::uint32_t>, std::int64_t, GroundAtomHash> shift_cache_;
  std::vector<std::uint32_t> shift_key_;
  std::vector<std::vector<std::uint32_t>> shift_lists_;
  // split shifts: by effect plan, the family's arguments -> fact map id, -2 (none) or -1 (no map)
  std::unordered_map<const EffectPlan*, std::unordered_map<std::vector<std::uint32_t>, std::int64_t, GroundAtomHash>>
      family_maps_;
  std::size_t binding_size_ = 0;
  std::unordered_map<std::vector<std::uint32_t>, std::uint32_t, GroundAtomHash> fact_map_ids_;
  std::unordered_map<std::vector<std::uint32_t>, std::uint32_t, GroundAtomHash> map_list_ranges_;
};

}  // namespace

GroundTask instantiate(const LiftedTask& lifted, AtomTable& table, const InstantiateOptions& options) {
  return Instantiator(lifted, table, options).run();
}

}  // namespace artiplan::task::detail
