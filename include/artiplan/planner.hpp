#pragma once
// The planner object: the one front door for parsing, grounding and solving, used by the CLI, the pipeline, the
// benchmarks and embedding programs alike.
//
//   artiplan::Planner planner = artiplan::Planner::from_files("domain.pddl", "problem.pddl", {.time_seconds = 10});
//   artiplan::Outcome outcome = planner.solve();
//   if (outcome.solved()) std::cout << outcome.to_ipc();
//   else std::cerr << artiplan::to_string(outcome.code) << ": " << outcome.message << "\n";
//
//   // Replanning: the same grounded task from another initial state, without parsing or grounding again.
//   outcome = planner.solve_from(new_initial_facts);
//
// Nothing throws for bad input or for a limit: every call returns an Outcome whose code says how it ended
// (artiplan/outcome.hpp). Nothing is global: any number of planners may run at once (one per thread).

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "artiplan/outcome.hpp"
#include "artiplan/pddl/ast.hpp"
#include "artiplan/pddl/diagnostics.hpp"
#include "artiplan/plan/plan_file.hpp"
#include "artiplan/plan/validator.hpp"
#include "artiplan/search/search.hpp"
#include "artiplan/task/grounder.hpp"
#include "artiplan/task/task.hpp"

namespace artiplan {

/// The code of a search status (solved → ok).
Code code_of(search::Status status);

struct Timings {
  double parse_seconds = 0;   ///< reading and checking the PDDL (0 for a planner made from an AST)
  double ground_seconds = 0;  ///< grounding (0 when the call reused the grounded task)
  double search_seconds = 0;
  double total_seconds = 0;  ///< since the budget's clock started (construction or set_budget)
};

/// How a Planner call ended, and what it produced.
struct Outcome {
  Code code = Code::ok;
  /// The search's own status when a search ran (solved, unsolvable, not_found, time_limit, ...).
  std::optional<search::Status> status;
  std::string message;                      ///< why, when not ok (PDDL errors: every diagnostic, formatted)
  plan::Plan plan;                          ///< the steps, when solved
  std::vector<task::OperatorId> operators;  ///< the same steps as operators of Planner::task()
  std::int64_t cost = 0;                    ///< total-cost with a cost metric, else the plan length
  bool action_costs = false;
  std::string engine;             ///< the engine that produced the result (for auto: the stage)
  search::Statistics statistics;  ///< of the search
  Timings timings;
  bool reground = false;  ///< solve_from could not reuse the grounded task and grounded again

  [[nodiscard]] bool ok() const { return code == Code::ok; }
  [[nodiscard]] bool solved() const { return code == Code::ok && status == search::Status::solved; }
  /// The plan in IPC format: one step per line and a final "; cost = N (unit cost|general cost)" comment.
  [[nodiscard]] std::string to_ipc() const;
};

/// Time and memory for a planner's work, counted from the moment the planner was made (or set_budget).
struct Budget {
  double time_seconds = std::numeric_limits<double>::infinity();
  std::size_t memory_mib = 0;  ///< 0: no limit
};

class Planner {
 public:
  /// Reads and checks the files. Never throws for bad input: loaded() says whether they parsed.
  static Planner from_files(const std::string& domain_path, const std::string& problem_path, Budget budget = {});
  static Planner from_strings(std::string_view domain_text, std::string_view problem_text, Budget budget = {},
                              std::string_view domain_name = "<domain>", std::string_view problem_name = "<problem>");
  /// From ASTs that a program built (e.g. an encoder); the domain should come from the parser (it is checked).
  static Planner from_ast(pddl::Domain domain, pddl::Problem problem, Budget budget = {});

  Planner(Planner&&) noexcept;
  Planner& operator=(Planner&&) noexcept;
  ~Planner();

  /// ok, or bad_input with every parse error; warnings are in diagnostics().
  [[nodiscard]] const Outcome& loaded() const;
  [[nodiscard]] const pddl::Diagnostics& diagnostics() const;
  [[nodiscard]] const pddl::Domain& domain() const;
  /// The problem as it stands: after solve_from, with the new initial state.
  [[nodiscard]] const pddl::Problem& problem() const;

  /// Restarts the clock with a new budget (e.g. before each replan of an execution loop).
  void set_budget(Budget budget);

  /// Grounds the task (once; later calls return at once). Stops at the budget's time limit.
  Outcome ground(const task::GroundingOptions& options = {});
  [[nodiscard]] bool grounded() const;
  /// The grounded task; only after a successful ground() or solve().
  [[nodiscard]] const task::Task& task() const;
  [[nodiscard]] const task::GroundingStatistics& grounding_statistics() const;

  /// Grounds if needed and solves. The time limit is the tighter of the budget's remaining time and
  /// options.limits; the memory limit is options.limits.memory_mib, or the budget's when that is 0. An unknown
  /// engine or options it does not take (search::check_engine_options) give bad_input before anything is
  /// grounded; so they do for solve_from.
  Outcome solve(search::SearchOptions options = {});

  /// Solves from another initial state, given as the facts of task() that hold (non-derived; every fact not
  /// listed is false). Never grounds again: facts must describe a state of the same task. A fact out of range,
  /// a derived fact or two facts of one finite-domain variable give bad_input. The search's compiled form of
  /// the task is made on the first replan and kept for the next ones (the task is then not split into
  /// independent parts: SearchOptions::decompose does not apply).
  Outcome solve_from(std::span<const task::FactId> initial_facts, search::SearchOptions options = {});

  /// Solves from another initial state given as ground atoms (the whole new :init, without numeric facts). The
  /// grounded task is reused when it can represent the state (every atom a fact of the task or one of the
  /// problem's static atoms, all of those kept); otherwise the problem is grounded again (Outcome::reground).
  Outcome solve_from(const std::vector<pddl::Atom>& initial_atoms, search::SearchOptions options = {});

  /// The fact of task() for a ground atom, if the task has one (static and unreachable atoms have none).
  [[nodiscard]] std::optional<task::FactId> fact(std::string_view predicate,
                                                 std::span<const std::string> arguments) const;

  /// Checks a plan against the current domain and problem with the lifted validator (which shares no code with
  /// grounding or search).
  [[nodiscard]] plan::ValidationResult validate(const plan::Plan& plan) const;

 private:
  struct State;
  explicit Planner(std::unique_ptr<State> state);
  template <typename ParseDomain, typename ParseProblem>
  static std::unique_ptr<State> parsed(Budget budget, ParseDomain parse_domain, ParseProblem parse_problem);
  std::unique_ptr<State> state_;
};

}  // namespace artiplan
