// The planner object: parse → ground → solve under one budget, and replanning on the grounded task.

#include "artiplan/planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <new>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

#include "artiplan/pddl/parser.hpp"

namespace artiplan {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_between(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

// One key per ground atom: the predicate and the objects, separated by a byte no name contains.
std::string atom_key(std::string_view predicate, std::span<const std::string> arguments) {
  std::string key(predicate);
  for (const std::string& a : arguments) {
    key += '\x1f';
    key += a;
  }
  return key;
}

std::string atom_key(const pddl::Atom& atom) {
  std::string key(atom.predicate);
  for (const pddl::Term& t : atom.arguments) {
    key += '\x1f';
    key += t.name;
  }
  return key;
}

Outcome failure(Code code, std::string message) {
  Outcome outcome;
  outcome.code = code;
  outcome.message = std::move(message);
  return outcome;
}

// bad_input naming the engine and the option when `options` do not suit the engine; ok otherwise.
Outcome check_options(const search::SearchOptions& options) {
  std::string problem = search::check_engine_options(options.engine, options.engine_options);
  return problem.empty() ? Outcome{} : failure(Code::bad_input, std::move(problem));
}

}  // namespace

Code code_of(search::Status status) {
  switch (status) {
    case search::Status::solved:
      return Code::ok;
    case search::Status::unsolvable:
      return Code::unsolvable;
    case search::Status::not_found:
      return Code::not_found;
    case search::Status::time_limit:
      return Code::time_limit;
    case search::Status::memory_limit:
      return Code::memory_limit;
    case search::Status::unsupported:
      return Code::unsupported;
  }
  return Code::internal;
}

std::string Outcome::to_ipc() const {
  return plan::write_plan(plan) + "; cost = " + std::to_string(cost) +
         (action_costs ? " (general cost)" : " (unit cost)") + "\n";
}

struct Planner::State {
  Clock::time_point start = Clock::now();
  Budget budget;
  pddl::Diagnostics diagnostics;
  Outcome loaded;
  double parse_seconds = 0;
  pddl::Domain domain;
  pddl::Problem problem;
  std::optional<task::Task> task;
  // The task compiled for search, kept for replanning (solve_from) once the first replan has made it.
  std::unique_ptr<search::PreparedTask> prepared;
  task::GroundingStatistics grounding;
  // Built on first use after grounding: the fact of every ground atom, and the problem's initial atoms that
  // are no fact of the task (static, or true and never deleted), which a reused task silently assumes.
  std::unordered_map<std::string, task::FactId> fact_index;
  std::vector<pddl::Atom> fixed_initial_atoms;
  std::unordered_set<std::string> fixed_initial_keys;
  bool indexed = false;

  [[nodiscard]] double elapsed() const { return seconds_between(start, Clock::now()); }
  [[nodiscard]] double remaining() const { return budget.time_seconds - elapsed(); }

  void reset_task() {
    prepared.reset();
    task.reset();
    fact_index.clear();
    fixed_initial_atoms.clear();
    fixed_initial_keys.clear();
    indexed = false;
  }

  void index() {
    if (indexed) return;
    for (task::FactId f = 0; f < task->num_facts(); ++f) {
      const task::AtomView atom = task->atom(f);
      if (!atom.predicate.empty()) fact_index.emplace(atom_key(atom.predicate, atom.arguments), f);
    }
    for (const pddl::Atom& atom : problem.init) {
      std::string key = atom_key(atom);
      if (fact_index.contains(key)) continue;
      if (fixed_initial_keys.insert(std::move(key)).second) fixed_initial_atoms.push_back(atom);
    }
    indexed = true;
  }
};

Planner::Planner(std::unique_ptr<State> state) : state_(std::move(state)) {}
Planner::Planner(Planner&&) noexcept = default;
Planner& Planner::operator=(Planner&&) noexcept = default;
Planner::~Planner() = default;

// Parses with `parse_domain` and `parse_problem` (files or strings), recording every diagnostic.
template <typename ParseDomain, typename ParseProblem>
std::unique_ptr<Planner::State> Planner::parsed(Budget budget, ParseDomain parse_domain, ParseProblem parse_problem) {
  auto state = std::make_unique<State>();
  state->budget = budget;
  std::optional<pddl::Domain> domain = parse_domain(state->diagnostics);
  std::optional<pddl::Problem> problem;
  if (domain) problem = parse_problem(*domain, state->diagnostics);
  state->parse_seconds = state->elapsed();
  if (!domain || !problem) {
    state->loaded = failure(Code::bad_input, state->diagnostics.format());
  } else {
    state->domain = std::move(*domain);
    state->problem = std::move(*problem);
  }
  state->loaded.timings.parse_seconds = state->loaded.timings.total_seconds = state->parse_seconds;
  return state;
}

Planner Planner::from_strings(std::string_view domain_text, std::string_view problem_text, Budget budget,
                              std::string_view domain_name, std::string_view problem_name) {
  return Planner(parsed(
      budget, [&](pddl::Diagnostics& d) { return pddl::parse_domain(domain_text, domain_name, d); },
      [&](const pddl::Domain& domain, pddl::Diagnostics& d) {
        return pddl::parse_problem(problem_text, problem_name, domain, d);
      }));
}

Planner Planner::from_files(const std::string& domain_path, const std::string& problem_path, Budget budget) {
  return Planner(parsed(
      budget, [&](pddl::Diagnostics& d) { return pddl::parse_domain_file(domain_path, d); },
      [&](const pddl::Domain& domain, pddl::Diagnostics& d) {
        return pddl::parse_problem_file(problem_path, domain, d);
      }));
}

Planner Planner::from_ast(pddl::Domain domain, pddl::Problem problem, Budget budget) {
  auto state = std::make_unique<State>();
  state->budget = budget;
  state->domain = std::move(domain);
  state->problem = std::move(problem);
  return Planner(std::move(state));
}

const Outcome& Planner::loaded() const {
  return state_->loaded;
}
const pddl::Diagnostics& Planner::diagnostics() const {
  return state_->diagnostics;
}
const pddl::Domain& Planner::domain() const {
  return state_->domain;
}
const pddl::Problem& Planner::problem() const {
  return state_->problem;
}
bool Planner::grounded() const {
  return state_->task.has_value();
}
const task::GroundingStatistics& Planner::grounding_statistics() const {
  return state_->grounding;
}

const task::Task& Planner::task() const {
  if (!state_->task) throw std::logic_error("Planner::task() before a successful ground()");
  return *state_->task;
}

void Planner::set_budget(Budget budget) {
  state_->budget = budget;
  state_->start = Clock::now();
}

Outcome Planner::ground(const task::GroundingOptions& options) {
  State& s = *state_;
  if (!s.loaded.ok()) return s.loaded;
  Outcome outcome;
  outcome.timings.parse_seconds = s.parse_seconds;
  if (!s.task) {
    task::GroundingOptions grounding = options;
    if (std::isfinite(s.budget.time_seconds)) {
      grounding.stop = [&s, inner = options.stop] { return s.remaining() <= 0 || (inner && inner()); };
    }
    const auto begin = Clock::now();
    try {
      s.grounding = {};
      s.task = task::ground(s.domain, s.problem, grounding, &s.grounding);
    } catch (const task::TimeLimitError& e) {
      outcome = failure(Code::time_limit, e.what());
    } catch (const task::UnsupportedError& e) {
      outcome = failure(Code::unsupported, e.diagnostics().format());
    } catch (const pddl::PddlError& e) {
      outcome = failure(Code::bad_input, e.diagnostics().format());
    } catch (const std::length_error& e) {
      outcome = failure(Code::unsupported, e.what());
    } catch (const std::bad_alloc&) {
      outcome = failure(Code::memory_limit, "out of memory while grounding");
    }
    outcome.timings.ground_seconds = seconds_between(begin, Clock::now());
  }
  outcome.timings.total_seconds = s.elapsed();
  return outcome;
}

namespace {

// Searches `task`; with `prepared`, on its compiled form, made on the first call and then refreshed.
Outcome run_search(const task::Task& task, std::unique_ptr<search::PreparedTask>* prepared,
                   search::SearchOptions options, double remaining_seconds, std::size_t budget_memory_mib) {
  options.limits.time_seconds = std::min(options.limits.time_seconds, std::max(1e-3, remaining_seconds));
  if (options.limits.memory_mib == 0) options.limits.memory_mib = budget_memory_mib;
  Outcome outcome;
  search::SearchResult result;
  try {
    if (prepared == nullptr) {
      result = search::solve(task, options);
    } else {
      if (*prepared)
        (*prepared)->refresh_initial_state();
      else
        *prepared = std::make_unique<search::PreparedTask>(task);
      result = search::solve(**prepared, options);
    }
  } catch (const std::bad_alloc&) {
    result.status = search::Status::memory_limit;
    result.message = "out of memory during search";
    result.engine = options.engine;
  }
  outcome.status = result.status;
  outcome.code = code_of(result.status);
  outcome.message = result.message;
  outcome.engine = result.engine;
  outcome.statistics = result.statistics;
  outcome.timings.search_seconds = result.statistics.search_seconds;
  outcome.action_costs = task.has_action_costs();
  if (result.status == search::Status::solved) {
    outcome.cost = result.cost;
    outcome.operators = result.plan;
    outcome.plan.reserve(result.plan.size());
    for (task::OperatorId id : result.plan) {
      const task::OperatorView op = task.op(id);
      plan::PlanStep step;
      step.action = std::string(op.name);
      step.arguments.assign(op.arguments.begin(), op.arguments.end());
      outcome.plan.push_back(std::move(step));
    }
  }
  return outcome;
}

}  // namespace

Outcome Planner::solve(search::SearchOptions options) {
  State& s = *state_;
  if (Outcome checked = check_options(options); !checked.ok()) return checked;
  Outcome grounding = ground();
  if (!grounding.ok()) return grounding;
  Outcome outcome = run_search(*s.task, nullptr, std::move(options), s.remaining(), s.budget.memory_mib);
  outcome.timings.parse_seconds = grounding.timings.parse_seconds;
  outcome.timings.ground_seconds = grounding.timings.ground_seconds;
  outcome.timings.total_seconds = s.elapsed();
  outcome.statistics.total_seconds = outcome.timings.total_seconds;
  return outcome;
}

Outcome Planner::solve_from(std::span<const task::FactId> initial_facts, search::SearchOptions options) {
  State& s = *state_;
  if (Outcome checked = check_options(options); !checked.ok()) return checked;
  Outcome grounding = ground();
  if (!grounding.ok()) return grounding;
  try {
    s.task->replace_initial(std::vector<task::FactId>(initial_facts.begin(), initial_facts.end()));
  } catch (const std::invalid_argument& e) {
    return failure(Code::bad_input, e.what());
  }
  // The lifted problem follows, so that validate() checks plans from the new state.
  s.index();
  std::vector<pddl::Atom> init = s.fixed_initial_atoms;
  for (task::FactId f : s.task->initial_facts()) {
    const task::AtomView atom = s.task->atom(f);
    pddl::Atom a;
    a.predicate = std::string(atom.predicate);
    for (const std::string& argument : atom.arguments) a.arguments.push_back(pddl::Term{argument, {}});
    init.push_back(std::move(a));
  }
  s.problem.init = std::move(init);
  Outcome outcome = run_search(*s.task, &s.prepared, std::move(options), s.remaining(), s.budget.memory_mib);
  outcome.timings.ground_seconds = grounding.timings.ground_seconds;
  outcome.timings.total_seconds = s.elapsed();
  outcome.statistics.total_seconds = outcome.timings.total_seconds;
  return outcome;
}

Outcome Planner::solve_from(const std::vector<pddl::Atom>& initial_atoms, search::SearchOptions options) {
  State& s = *state_;
  if (Outcome checked = check_options(options); !checked.ok()) return checked;
  Outcome grounding = ground();
  if (!grounding.ok()) return grounding;
  s.index();
  // Reuse the task when the new state differs from the old one in facts of the task only.
  std::vector<task::FactId> facts;
  std::unordered_set<std::string> fixed_seen;
  bool representable = true;
  for (const pddl::Atom& atom : initial_atoms) {
    std::string key = atom_key(atom);
    if (auto found = s.fact_index.find(key); found != s.fact_index.end()) {
      if (!s.task->fact(found->second).derived) facts.push_back(found->second);
      continue;
    }
    if (s.fixed_initial_keys.contains(key)) {
      fixed_seen.insert(std::move(key));
      continue;
    }
    representable = false;
    break;
  }
  representable = representable && fixed_seen.size() == s.fixed_initial_keys.size();
  if (representable) {
    std::sort(facts.begin(), facts.end());
    facts.erase(std::unique(facts.begin(), facts.end()), facts.end());
    try {
      s.task->replace_initial(facts);
    } catch (const std::invalid_argument&) {
      representable = false;  // the state breaks an invariant of the task: ground the new problem instead
    }
  }
  if (representable) {
    s.problem.init = initial_atoms;
    Outcome outcome = run_search(*s.task, &s.prepared, std::move(options), s.remaining(), s.budget.memory_mib);
    outcome.timings.total_seconds = s.elapsed();
    outcome.statistics.total_seconds = outcome.timings.total_seconds;
    return outcome;
  }
  s.problem.init = initial_atoms;
  s.reset_task();
  Outcome outcome = solve(std::move(options));
  outcome.reground = true;
  return outcome;
}

std::optional<task::FactId> Planner::fact(std::string_view predicate, std::span<const std::string> arguments) const {
  State& s = *state_;
  if (!s.task) return std::nullopt;
  s.index();
  auto found = s.fact_index.find(atom_key(predicate, arguments));
  if (found == s.fact_index.end()) return std::nullopt;
  return found->second;
}

plan::ValidationResult Planner::validate(const plan::Plan& plan) const {
  return plan::validate(state_->domain, state_->problem, plan);
}

}  // namespace artiplan
