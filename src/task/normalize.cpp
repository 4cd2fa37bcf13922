// Normalisation: types compiled into static type predicates, conditions into negation normal form
// (universal quantifiers expanded over the objects, existentials turned into variables), then into
// disjunctive normal form, with a cap on the number of conjunctions (bigger disjunctions become derived
// predicates). Ground literals over static predicates are evaluated on the way.

#include "task/normalize.hpp"

#include <algorithm>
#include <unordered_map>

#include "artiplan/task/grounder.hpp"
#include "task/atom_table.hpp"

namespace artiplan::task::detail {
namespace {

[[noreturn]] void fail(const pddl::Location& where, const std::string& message) {
  pddl::Diagnostics d;
  d.error(where, message);
  throw pddl::PddlError(std::move(d));
}

[[noreturn]] void unsupported(const pddl::Location& where, const std::string& message) {
  pddl::Diagnostics d;
  d.error(where, message);
  throw UnsupportedError(std::move(d));
}

/// A condition in negation normal form. Variables introduced (by exists) while converting a node have ids
/// in [vars_begin, vars_end): they are local to it, which matters when it is compiled into an axiom.
struct Formula {
  enum class Kind { constant, literal, conjunction, disjunction };
  Kind kind = Kind::constant;
  bool value = true;
  LiftedLiteral literal;
  std::vector<Formula> children;
  std::uint32_t vars_begin = 0;
  std::uint32_t vars_end = 0;
};

Formula constant(bool value) {
  Formula f;
  f.value = value;
  return f;
}

/// `and`/`or` with constants folded and nested nodes of the same kind flattened.
Formula combine(Formula::Kind kind, std::vector<Formula> children, std::uint32_t vars_begin, std::uint32_t vars_end) {
  const bool absorbing = kind == Formula::Kind::disjunction;  // true absorbs or, false absorbs and
  Formula out;
  out.kind = kind;
  out.vars_begin = vars_begin;
  out.vars_end = vars_end;
  for (Formula& child : children) {
    if (child.kind == Formula::Kind::constant) {
      if (child.value == absorbing) return constant(absorbing);
      continue;
    }
    if (child.kind == kind) {
      for (Formula& grandchild : child.children) out.children.push_back(std::move(grandchild));
    } else {
      out.children.push_back(std::move(child));
    }
  }
  if (out.children.empty()) return constant(!absorbing);
  if (out.children.size() == 1) {
    Formula single = std::move(out.children.front());
    single.vars_begin = std::min(single.vars_begin, vars_begin);
    single.vars_end = std::max(single.vars_end, vars_end);
    return single;
  }
  return out;
}

using Conjunction = std::vector<LiftedLiteral>;

/// Adds `literals` to `into`; false when that makes it contradictory (p and not p).
bool merge_into(Conjunction& into, const Conjunction& literals) {
  for (const LiftedLiteral& l : literals) {
    bool duplicate = false;
    for (const LiftedLiteral& m : into) {
      if (m.atom == l.atom) {
        if (m.positive != l.positive) return false;
        duplicate = true;
        break;
      }
    }
    if (!duplicate) into.push_back(l);
  }
  return true;
}

struct Scope {
  std::vector<PredicateId> var_types;
  std::vector<std::pair<std::string, Term>> env;  // innermost binding last

  std::uint32_t add_variable(const std::string& name, PredicateId type) {
    const auto id = static_cast<std::uint32_t>(var_types.size());
    var_types.push_back(type);
    env.emplace_back(name, static_cast<Term>(id));
    return id;
  }
  const Term* find(const std::string& name) const {
    for (auto it = env.rbegin(); it != env.rend(); ++it)
      if (it->first == name) return &it->second;
    return nullptr;
  }
  [[nodiscard]] std::uint32_t next_variable() const { return static_cast<std::uint32_t>(var_types.size()); }
};

/// Collects one `when`/`forall` node's literals before its condition is split into DNF.
struct EffectGroup {
  std::vector<std::uint32_t> variables;
  std::vector<Formula> conditions;
  std::vector<LiftedAtom> add;
  std::vector<LiftedAtom> del;
};

class Normalizer {
 public:
  Normalizer(const pddl::Domain& domain, const pddl::Problem& problem, const NormalizeOptions& options)
      : domain_(domain), problem_(problem), options_(options) {}

  LiftedTask run() {
    task_.domain_name = domain_.name;
    task_.problem_name = problem_.name;
    collect_types();
    collect_objects();
    collect_predicates();
    collect_init();
    collect_functions();
    collect_metric();
    for (const pddl::Action& action : domain_.actions) normalize_action(action);
    for (const pddl::DerivedPredicate& derived : domain_.derived_predicates) normalize_derived(derived);
    normalize_goal();
    return std::move(task_);
  }

 private:
  // ---- types and objects ------------------------------------------------------------------------------
  std::uint32_t intern_type(const std::string& name) {
    auto [it, inserted] = type_index_.try_emplace(name, static_cast<std::uint32_t>(type_parents_.size()));
    if (inserted) type_parents_.emplace_back();
    return it->second;
  }

  void collect_types() {
    intern_type("object");
    for (const pddl::TypeDeclaration& t : domain_.types) {
      const std::uint32_t id = intern_type(t.name);
      for (const std::string& parent : t.parents) {
        const std::uint32_t p = intern_type(parent);
        type_parents_[id].push_back(p);
      }
    }
    // ancestors (the type itself included), by depth-first search; cycles are cut by the visited marks
    const std::size_t n = type_parents_.size();
    type_ancestors_.assign(n, {});
    for (std::uint32_t t = 0; t < n; ++t) {
      std::vector<bool> seen(n, false);
      std::vector<std::uint32_t> stack{t};
      while (!stack.empty()) {
        const std::uint32_t u = stack.back();
        stack.pop_back();
        if (seen[u]) continue;
        seen[u] = true;
        type_ancestors_[t].push_back(u);
        for (std::uint32_t p : type_parents_[u]) stack.push_back(p);
      }
      if (!seen[0]) type_ancestors_[t].push_back(0);  // everything is an object
    }
    type_members_.assign(n, {});
  }

  std::uint32_t known_type(const std::string& name, const pddl::Location& where) {
    auto it = type_index_.find(name);
    if (it == type_index_.end()) fail(where, "unknown type '" + name + "'");
    return it->second;
  }

  void add_object(const pddl::TypedName& o) {
    auto [it, inserted] = object_index_.try_emplace(o.name, static_cast<ObjectId>(task_.objects.size()));
    if (inserted) {
      task_.objects.push_back(o.name);
      object_types_.emplace_back();
    }
    std::vector<std::uint32_t>& types = object_types_[it->second];
    if (o.types.empty()) types.push_back(0);
    for (const std::string& t : o.types) types.push_back(known_type(t, o.location));
  }

  void collect_objects() {
    for (const pddl::TypedName& c : domain_.constants) add_object(c);
    for (const pddl::TypedName& o : problem_.objects) add_object(o);
    std::vector<std::uint32_t> last_object(type_parents_.size(), UINT32_MAX);
    for (ObjectId o = 0; o < task_.objects.size(); ++o) {
      for (std::uint32_t declared : object_types_[o]) {
        for (std::uint32_t t : type_ancestors_[declared]) {
          if (last_object[t] == o) continue;
          last_object[t] = o;
          type_members_[t].push_back(o);
        }
      }
    }
  }

  /// The static unary predicate for a (possibly `either`) type, created on first use.
  PredicateId type_predicate(const std::vector<std::string>& types, const pddl::Location& where) {
    std::vector<std::string> names = types.empty() ? std::vector<std::string>{"object"} : types;
    std::sort(names.begin(), names.end());
    names.erase(std::unique(names.begin(), names.end()), names.end());
    std::string key;
    for (const std::string& n : names) {
      if (!key.empty()) key += '|';
      key += n;
    }
    auto found = type_predicates_.find(key);
    if (found != type_predicates_.end()) return found->second;
    std::vector<ObjectId> members;
    for (const std::string& n : names) {
      const std::vector<ObjectId>& m = type_members_[known_type(n, where)];
      members.insert(members.end(), m.begin(), m.end());
    }
    std::sort(members.begin(), members.end());
    members.erase(std::unique(members.begin(), members.end()), members.end());
    std::string name = "type:";
    name += key;
    const PredicateId id = add_predicate(std::move(name), 1, PredicateKind::type);
    for (ObjectId o : members) task_.init.push_back(LiftedAtom{id, {constant_term(o)}});
    type_predicates_.emplace(key, id);
    type_objects_.emplace(id, std::move(members));
    return id;
  }

  const std::vector<ObjectId>& objects_of_type(PredicateId type) const { return type_objects_.at(type); }

  // ---- predicates, init, functions ----------------------------------------------------------------------
  PredicateId add_predicate(std::string name, std::uint32_t arity, PredicateKind kind) {
    const auto id = static_cast<PredicateId>(task_.predicates.size());
    task_.predicates.push_back(Predicate{std::move(name), arity, kind});
    return id;
  }

  void mark_fluents(const pddl::Effect& e) {
    if (e.kind == pddl::Effect::Kind::add || e.kind == pddl::Effect::Kind::del) {
      auto it = predicate_index_.find(e.atom.predicate);
      if (it != predicate_index_.end() && task_.predicates[it->second].kind == PredicateKind::fixed)
        task_.predicates[it->second].kind = PredicateKind::fluent;
    }
    for (const pddl::Effect& child : e.children) mark_fluents(child);
  }

  void collect_predicates() {
    task_.equality = add_predicate("=", 2, PredicateKind::equality);
    predicate_index_.emplace("=", task_.equality);
    for (const pddl::PredicateDeclaration& p : domain_.predicates) {
      if (predicate_index_.count(p.name)) fail(p.location, "predicate '" + p.name + "' is declared twice");
      predicate_index_.emplace(
          p.name, add_predicate(p.name, static_cast<std::uint32_t>(p.parameters.size()), PredicateKind::fixed));
    }
    for (const pddl::DerivedPredicate& d : domain_.derived_predicates) {
      auto it = predicate_index_.find(d.predicate);
      if (it == predicate_index_.end()) {
        it = predicate_index_
                 .emplace(d.predicate, add_predicate(d.predicate, static_cast<std::uint32_t>(d.parameters.size()),
                                                     PredicateKind::derived))
                 .first;
      }
      Predicate& p = task_.predicates[it->second];
      if (p.arity != d.parameters.size())
        fail(d.location, "derived predicate '" + d.predicate + "' has " + std::to_string(d.parameters.size()) +
                             " parameters but is declared with " + std::to_string(p.arity));
      p.kind = PredicateKind::derived;
    }
    for (const pddl::Action& a : domain_.actions) mark_fluents(a.effect);
  }

  PredicateId known_predicate(const pddl::Atom& atom) {
    auto it = predicate_index_.find(atom.predicate);
    if (it == predicate_index_.end()) fail(atom.location, "unknown predicate '" + atom.predicate + "'");
    const Predicate& p = task_.predicates[it->second];
    if (p.arity != atom.arguments.size())
      fail(atom.location, "predicate '" + atom.predicate + "' takes " + std::to_string(p.arity) + " arguments, not " +
                              std::to_string(atom.arguments.size()));
    return it->second;
  }

  ObjectId known_object(const pddl::Term& term) {
    auto it = object_index_.find(term.name);
    if (it == object_index_.end()) fail(term.location, "unknown object or constant '" + term.name + "'");
    return it->second;
  }

  void collect_init() {
    for (const pddl::Atom& atom : problem_.init) {
      if (atom.predicate == "=") continue;  // equality is built in
      const PredicateId p = known_predicate(atom);
      if (task_.predicates[p].kind == PredicateKind::derived)
        fail(atom.location, "derived predicate '" + atom.predicate + "' cannot be set in :init");
      LiftedAtom ground{p, {}};
      ground.args.reserve(atom.arguments.size());
      key_.clear();
      for (const pddl::Term& t : atom.arguments) {
        const ObjectId o = known_object(t);
        ground.args.push_back(constant_term(o));
        key_.push_back(o);
      }
      if (!static_fact_table(p).insert(p, key_.data()).second) continue;  // listed twice
      task_.init.push_back(std::move(ground));
    }
  }

  void collect_functions() {
    for (const pddl::FunctionDeclaration& f : domain_.functions) {
      function_index_.emplace(f.name, static_cast<std::uint32_t>(task_.function_names.size()));
      task_.function_names.push_back(f.name);
    }
    for (const pddl::NumericFact& fact : problem_.numeric_init) {
      auto it = function_index_.find(fact.function.predicate);
      if (it == function_index_.end()) fail(fact.location, "unknown function '" + fact.function.predicate + "'");
      std::vector<std::uint32_t> key{it->second};
      for (const pddl::Term& t : fact.function.arguments) key.push_back(known_object(t));
      task_.function_values[key] = fact.value;
    }
  }

  void collect_metric() {
    if (!problem_.metric) return;
    const pddl::Metric& m = *problem_.metric;
    const bool total_cost = m.expression.kind == pddl::NumericExpression::Kind::function &&
                            m.expression.function.predicate == "total-cost" && m.expression.function.arguments.empty();
    if (!m.minimize || !total_cost) unsupported(m.location, "only the metric (minimize (total-cost)) is supported");
    task_.use_costs = true;
  }

  // ---- conditions -----------------------------------------------------------------------------------
  Term term_of(const pddl::Term& t, const Scope& scope) {
    if (t.is_variable()) {
      const Term* bound = scope.find(t.name);
      if (bound == nullptr) fail(t.location, "undefined variable '" + t.name + "'");
      return *bound;
    }
    return constant_term(known_object(t));
  }

  Formula atom_formula(const pddl::Atom& atom, bool positive, const Scope& scope) {
    const PredicateId p = known_predicate(atom);
    LiftedLiteral l{LiftedAtom{p, {}}, positive};
    bool ground = true;
    for (const pddl::Term& t : atom.arguments) {
      l.atom.args.push_back(term_of(t, scope));
      ground = ground && is_constant(l.atom.args.back());
    }
    const PredicateKind kind = task_.predicates[p].kind;
    if (kind == PredicateKind::equality) {
      if (l.atom.args[0] == l.atom.args[1]) return constant(positive);
      if (ground) return constant(!positive);
    } else if (ground && kind == PredicateKind::fixed) {
      key_.clear();
      for (Term t : l.atom.args) key_.push_back(object_of(t));
      const bool listed = static_fact_table(p).find(p, key_.data()) != AtomTable::npos;
      return constant(listed ? positive : !positive);
    }
    Formula f;
    f.kind = Formula::Kind::literal;
    f.literal = std::move(l);
    return f;
  }

  /// Negation normal form of `c` (negated when !positive).
  Formula convert(const pddl::Condition& c, bool positive, Scope& scope) {
    using K = pddl::Condition::Kind;
    const std::uint32_t begin = scope.next_variable();
    switch (c.kind) {
      case K::atom:
        return atom_formula(c.atom, positive, scope);
      case K::negation:
        if (c.children.size() != 1) fail(c.location, "'not' takes exactly one condition");
        return convert(c.children[0], !positive, scope);
      case K::conjunction:
      case K::disjunction: {
        std::vector<Formula> children;
        for (const pddl::Condition& child : c.children) children.push_back(convert(child, positive, scope));
        const bool is_and = (c.kind == K::conjunction) == positive;
        return combine(is_and ? Formula::Kind::conjunction : Formula::Kind::disjunction, std::move(children), begin,
                       scope.next_variable());
      }
      case K::implication: {
        if (c.children.size() != 2) fail(c.location, "'imply' takes exactly two conditions");
        // a -> b  ==  (not a) or b;   not (a -> b)  ==  a and (not b)
        std::vector<Formula> children;
        children.push_back(convert(c.children[0], !positive, scope));
        children.push_back(convert(c.children[1], positive, scope));
        return combine(positive ? Formula::Kind::disjunction : Formula::Kind::conjunction, std::move(children), begin,
                       scope.next_variable());
      }
      case K::exists:
      case K::forall: {
        if (c.children.size() != 1) fail(c.location, "a quantifier takes exactly one condition");
        const bool existential = (c.kind == K::exists) == positive;
        if (existential) {
          const std::size_t env_size = scope.env.size();
          for (const pddl::TypedName& v : c.variables) scope.add_variable(v.name, type_predicate(v.types, v.location));
          Formula body = convert(c.children[0], positive, scope);
          scope.env.resize(env_size);
          body.vars_begin = std::min(body.vars_begin, begin);
          body.vars_end = std::max(body.vars_end, scope.next_variable());
          return body;
        }
        return expand_universal(c, 0, positive, scope, begin);
      }
    }
    fail(c.location, "unknown kind of condition");
  }

  /// A universal quantifier becomes the conjunction of its body over every object of the variables' types.
  Formula expand_universal(const pddl::Condition& c, std::size_t index, bool positive, Scope& scope,
                           std::uint32_t begin) {
    if (index == c.variables.size()) return convert(c.children[0], positive, scope);
    const pddl::TypedName& v = c.variables[index];
    std::vector<Formula> parts;
    for (ObjectId o : objects_of_type(type_predicate(v.types, v.location))) {
      scope.env.emplace_back(v.name, constant_term(o));
      parts.push_back(expand_universal(c, index + 1, positive, scope, begin));
      scope.env.pop_back();
      if (parts.back().kind == Formula::Kind::constant && !parts.back().value) break;
    }
    return combine(Formula::Kind::conjunction, std::move(parts), begin, scope.next_variable());
  }

  static void collect_variables(const Conjunction& conjunction, std::vector<std::uint32_t>& out) {
    for (const LiftedLiteral& l : conjunction)
      for (Term t : l.atom.args)
        if (!is_constant(t) && std::find(out.begin(), out.end(), static_cast<std::uint32_t>(t)) == out.end())
          out.push_back(static_cast<std::uint32_t>(t));
  }

  static std::size_t saturating_product(const std::vector<std::vector<Conjunction>>& parts) {
    std::size_t product = 1;
    for (const auto& p : parts) {
      if (p.empty()) return 0;
      product = product > (SIZE_MAX / p.size()) ? SIZE_MAX : product * p.size();
    }
    return product;
  }

  /// Disjunctive normal form; a disjunction too big to split is replaced by a derived predicate.
  std::vector<Conjunction> dnf(const Formula& f, const Scope& scope) {
    switch (f.kind) {
      case Formula::Kind::constant:
        return f.value ? std::vector<Conjunction>{Conjunction{}} : std::vector<Conjunction>{};
      case Formula::Kind::literal:
        return {Conjunction{f.literal}};
      case Formula::Kind::disjunction: {
        std::vector<Conjunction> out;
        for (const Formula& child : f.children) {
          std::vector<Conjunction> part = dnf(child, scope);
          for (Conjunction& c : part) out.push_back(std::move(c));
        }
        if (out.size() > options_.max_disjunction_copies) return {Conjunction{compile(out, f, scope)}};
        return out;
      }
      case Formula::Kind::conjunction: {
        std::vector<std::vector<Conjunction>> parts;
        for (const Formula& child : f.children) parts.push_back(dnf(child, scope));
        while (saturating_product(parts) > options_.max_disjunction_copies) {
          std::size_t largest = 0;
          for (std::size_t i = 1; i < parts.size(); ++i)
            if (parts[i].size() > parts[largest].size()) largest = i;
          parts[largest] = {Conjunction{compile(parts[largest], f.children[largest], scope)}};
        }
        if (std::all_of(parts.begin(), parts.end(), [](const auto& p) { return p.size() == 1; }))
          return merge_all(parts);
        std::vector<Conjunction> out{Conjunction{}};
        for (const std::vector<Conjunction>& part : parts) {
          std::vector<Conjunction> next;
          for (const Conjunction& left : out) {
            for (const Conjunction& right : part) {
              Conjunction merged = left;
              if (merge_into(merged, right)) next.push_back(std::move(merged));
            }
          }
          out = std::move(next);
        }
        return out;
      }
    }
    return {};
  }

  /// The conjunction of parts that are single conjunctions, in one pass (a goal of 10 000 atoms is one): the same
  /// literals in the same order as merging them one by one, duplicates found by hashing instead of scanning.
  static std::vector<Conjunction> merge_all(const std::vector<std::vector<Conjunction>>& parts) {
    Conjunction merged;
    std::unordered_map<std::vector<std::uint32_t>, bool, GroundAtomHash> seen;
    std::vector<std::uint32_t> key;
    for (const std::vector<Conjunction>& part : parts) {
      for (const LiftedLiteral& l : part.front()) {
        key.assign(1, l.atom.predicate);
        for (Term t : l.atom.args) key.push_back(static_cast<std::uint32_t>(t));
        const auto [it, inserted] = seen.emplace(key, l.positive);
        if (!inserted) {
          if (it->second != l.positive) return {};  // p and not p
          continue;
        }
        merged.push_back(l);
      }
    }
    return {std::move(merged)};
  }

  /// Compiles the disjunction of `conjunctions` (the DNF of `origin`) into a new derived predicate over
  /// the variables that are free in it; returns the literal that replaces it.
  LiftedLiteral compile(const std::vector<Conjunction>& conjunctions, const Formula& origin, const Scope& scope) {
    std::vector<std::uint32_t> used;
    for (const Conjunction& c : conjunctions) collect_variables(c, used);
    std::sort(used.begin(), used.end());
    std::vector<std::uint32_t> free;
    for (std::uint32_t v : used)
      if (v < origin.vars_begin || v >= origin.vars_end) free.push_back(v);
    std::string name = "or-";
    name += std::to_string(++task_.compiled_disjunctions);
    const PredicateId head =
        add_predicate(std::move(name), static_cast<std::uint32_t>(free.size()), PredicateKind::derived);
    for (const Conjunction& c : conjunctions) add_axiom(head, free, c, scope, pddl::Location{});
    LiftedLiteral literal{LiftedAtom{head, {}}, true};
    for (std::uint32_t v : free) literal.atom.args.push_back(static_cast<Term>(v));
    return literal;
  }

  /// Renumbers variables: `leading` first (in order), then the others as they appear.
  struct Renumbering {
    std::unordered_map<std::uint32_t, std::uint32_t> map;
    std::vector<PredicateId> types;
    std::uint32_t add(std::uint32_t old, const Scope& scope) {
      auto [it, inserted] = map.try_emplace(old, static_cast<std::uint32_t>(types.size()));
      if (inserted) types.push_back(scope.var_types[old]);
      return it->second;
    }
    Term term(Term t, const Scope& scope) {
      return is_constant(t) ? t : static_cast<Term>(add(static_cast<std::uint32_t>(t), scope));
    }
    LiftedAtom atom(const LiftedAtom& a, const Scope& scope) {
      LiftedAtom out{a.predicate, {}};
      for (Term t : a.args) out.args.push_back(term(t, scope));
      return out;
    }
  };

  void add_axiom(PredicateId head, const std::vector<std::uint32_t>& head_vars, const Conjunction& body,
                 const Scope& scope, const pddl::Location& where) {
    Renumbering r;
    for (std::uint32_t v : head_vars) r.add(v, scope);
    LiftedAxiom axiom;
    axiom.head = head;
    axiom.arity = static_cast<std::uint32_t>(head_vars.size());
    for (const LiftedLiteral& l : body) axiom.body.push_back(LiftedLiteral{r.atom(l.atom, scope), l.positive});
    axiom.variable_types = std::move(r.types);
    axiom.location = where;
    task_.axioms.push_back(std::move(axiom));
  }

  // ---- actions ---------------------------------------------------------------------------------------------
  LiftedAtom effect_atom(const pddl::Atom& atom, const Scope& scope) {
    const PredicateId p = known_predicate(atom);
    const PredicateKind kind = task_.predicates[p].kind;
    if (kind == PredicateKind::derived) fail(atom.location, "derived predicate '" + atom.predicate + "' in an effect");
    if (kind == PredicateKind::equality) fail(atom.location, "equality in an effect");
    LiftedAtom out{p, {}};
    for (const pddl::Term& t : atom.arguments) out.args.push_back(term_of(t, scope));
    return out;
  }

  void add_cost(const pddl::Effect& e, const Scope& scope, LiftedCost& cost) {
    if (e.atom.predicate != "total-cost" || !e.atom.arguments.empty())
      unsupported(e.location, "numeric effects are supported on (total-cost) only");
    if (!e.value) fail(e.location, "'increase' without a value");
    const pddl::NumericExpression& v = *e.value;
    cost.location = e.location;
    if (v.kind == pddl::NumericExpression::Kind::number) {
      cost.constant += v.number;
      return;
    }
    auto it = function_index_.find(v.function.predicate);
    if (it == function_index_.end()) fail(v.location, "unknown function '" + v.function.predicate + "'");
    FunctionTerm term{it->second, {}, v.location};
    for (const pddl::Term& t : v.function.arguments) term.args.push_back(term_of(t, scope));
    cost.terms.push_back(std::move(term));
  }

  void convert_effect(const pddl::Effect& e, std::size_t group, std::vector<EffectGroup>& groups, Scope& scope,
                      LiftedCost& cost) {
    using K = pddl::Effect::Kind;
    switch (e.kind) {
      case K::add:
        groups[group].add.push_back(effect_atom(e.atom, scope));
        return;
      case K::del:
        groups[group].del.push_back(effect_atom(e.atom, scope));
        return;
      case K::conjunction:
        for (const pddl::Effect& child : e.children) convert_effect(child, group, groups, scope, cost);
        return;
      case K::forall: {
        EffectGroup inner;
        inner.variables = groups[group].variables;
        inner.conditions = groups[group].conditions;
        const std::size_t env_size = scope.env.size();
        for (const pddl::TypedName& v : e.variables)
          inner.variables.push_back(scope.add_variable(v.name, type_predicate(v.types, v.location)));
        groups.push_back(std::move(inner));
        for (const pddl::Effect& child : e.children) convert_effect(child, groups.size() - 1, groups, scope, cost);
        scope.env.resize(env_size);
        return;
      }
      case K::when: {
        if (!e.condition) fail(e.location, "'when' without a condition");
        EffectGroup inner;
        inner.variables = groups[group].variables;
        inner.conditions = groups[group].conditions;
        inner.conditions.push_back(convert(*e.condition, true, scope));
        groups.push_back(std::move(inner));
        for (const pddl::Effect& child : e.children) convert_effect(child, groups.size() - 1, groups, scope, cost);
        return;
      }
      case K::increase:
        if (group != 0) unsupported(e.location, "action costs inside 'forall' or 'when' are not supported");
        add_cost(e, scope, cost);
        return;
    }
  }

  void normalize_action(const pddl::Action& action) {
    Scope scope;
    for (const pddl::TypedName& p : action.parameters) scope.add_variable(p.name, type_predicate(p.types, p.location));
    const auto num_parameters = static_cast<std::uint32_t>(action.parameters.size());
    const Formula precondition = convert(action.precondition, true, scope);
    const std::uint32_t precondition_end = scope.next_variable();
    const std::size_t env_size = scope.env.size();
    std::vector<EffectGroup> groups(1);
    LiftedCost cost;
    cost.location = action.location;
    convert_effect(action.effect, 0, groups, scope, cost);
    scope.env.resize(env_size);

    // Effect schemes, one per disjunct of each group's condition (effect variables keep scope ids here).
    std::vector<LiftedEffect> effects;
    for (EffectGroup& g : groups) {
      if (g.add.empty() && g.del.empty()) continue;
      const Formula condition = combine(Formula::Kind::conjunction, std::move(g.conditions), 0, 0);
      for (Conjunction& c : dnf(condition, scope)) {
        LiftedEffect e;
        e.variables = g.variables;
        std::vector<std::uint32_t> used;
        collect_variables(c, used);
        for (std::uint32_t v : used)
          if (v >= precondition_end && std::find(e.variables.begin(), e.variables.end(), v) == e.variables.end())
            e.variables.push_back(v);
        e.condition = std::move(c);
        e.add = g.add;
        e.del = g.del;
        effects.push_back(std::move(e));
      }
    }

    for (const Conjunction& pre : dnf(precondition, scope)) {
      Renumbering r;
      for (std::uint32_t v = 0; v < num_parameters; ++v) r.add(v, scope);
      LiftedAction out;
      out.name = action.name;
      out.location = action.location;
      out.num_parameters = num_parameters;
      for (const LiftedLiteral& l : pre) out.precondition.push_back(LiftedLiteral{r.atom(l.atom, scope), l.positive});
      for (const FunctionTerm& t : cost.terms)
        for (Term a : t.args) r.term(a, scope);
      out.num_bound = static_cast<std::uint32_t>(r.types.size());
      for (const LiftedEffect& e : effects) {
        LiftedEffect copy;
        for (std::uint32_t v : e.variables) copy.variables.push_back(r.add(v, scope));
        for (const LiftedLiteral& l : e.condition)
          copy.condition.push_back(LiftedLiteral{r.atom(l.atom, scope), l.positive});
        for (const LiftedAtom& a : e.add) copy.add.push_back(r.atom(a, scope));
        for (const LiftedAtom& a : e.del) copy.del.push_back(r.atom(a, scope));
        out.effects.push_back(std::move(copy));
      }
      out.cost = cost;
      for (FunctionTerm& t : out.cost.terms)
        for (Term& a : t.args) a = r.term(a, scope);
      out.variable_types = std::move(r.types);
      task_.actions.push_back(std::move(out));
    }
  }

  void normalize_derived(const pddl::DerivedPredicate& derived) {
    Scope scope;
    std::vector<std::uint32_t> head_vars;
    for (const pddl::TypedName& p : derived.parameters)
      head_vars.push_back(scope.add_variable(p.name, type_predicate(p.types, p.location)));
    const PredicateId head = predicate_index_.at(derived.predicate);
    const Formula body = convert(derived.body, true, scope);
    for (const Conjunction& c : dnf(body, scope)) add_axiom(head, head_vars, c, scope, derived.location);
  }

  void normalize_goal() {
    Scope scope;
    const Formula goal = convert(problem_.goal, true, scope);
    std::vector<Conjunction> conjunctions = dnf(goal, scope);
    if (conjunctions.size() == 1) {
      std::vector<std::uint32_t> vars;
      collect_variables(conjunctions[0], vars);
      if (vars.empty()) {
        task_.goal = std::move(conjunctions[0]);
        return;
      }
    }
    // A disjunctive or existential goal becomes a derived predicate (with no axiom: an impossible goal).
    const PredicateId head = add_predicate("goal-reached", 0, PredicateKind::derived);
    for (const Conjunction& c : conjunctions) add_axiom(head, {}, c, scope, problem_.goal.location);
    task_.goal = {LiftedLiteral{LiftedAtom{head, {}}, true}};
  }

  const pddl::Domain& domain_;
  const pddl::Problem& problem_;
  NormalizeOptions options_;
  LiftedTask task_;

  std::unordered_map<std::string, std::uint32_t> type_index_;
  std::vector<std::vector<std::uint32_t>> type_parents_;
  std::vector<std::vector<std::uint32_t>> type_ancestors_;
  std::vector<std::vector<ObjectId>> type_members_;
  std::unordered_map<std::string, PredicateId> type_predicates_;
  std::unordered_map<PredicateId, std::vector<ObjectId>> type_objects_;
  std::unordered_map<std::string, ObjectId> object_index_;
  std::vector<std::vector<std::uint32_t>> object_types_;
  std::unordered_map<std::string, PredicateId> predicate_index_;
  std::unordered_map<std::string, std::uint32_t> function_index_;
  /// The table of :init atoms, its predicates registered up to `p` (ids as in task_.predicates).
  AtomTable& static_fact_table(PredicateId p) {
    while (static_facts_.num_predicates() <= p)
      static_facts_.add_predicate(task_.predicates[static_facts_.num_predicates()].arity);
    return static_facts_;
  }
  AtomTable static_facts_;          // every :init atom
  std::vector<std::uint32_t> key_;  // scratch: an atom's object ids
};

}  // namespace

LiftedTask normalize(const pddl::Domain& domain, const pddl::Problem& problem, const NormalizeOptions& options) {
  return Normalizer(domain, problem, options).run();
}

}  // namespace artiplan::task::detail
