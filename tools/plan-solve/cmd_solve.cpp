// plan-solve solve: parse, ground and solve a problem; the plan in IPC format, statistics on stderr or in JSON.

#include <chrono>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "artiplan/pddl/parser.hpp"
#include "artiplan/search/search.hpp"
#include "artiplan/task/grounder.hpp"
#include "commands.hpp"

namespace artiplan::cli {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

struct SolveOptions {
  std::string domain;
  std::string problem;
  std::string engine = "auto";
  double time_limit = 0;  // 0: none
  std::size_t memory_limit_mib = 0;
  std::string plan_file;
  bool json = false;
  bool anytime = false;
  int width = 2;
  std::string heuristic;
  double weight = 1.0;
  bool list_engines = false;
  bool quiet = false;
};

int bad_input(const SolveOptions& options, const std::string& message) {
  if (options.json) std::cout << nlohmann::json{{"status", "bad input"}, {"error", message}}.dump(2) << "\n";
  std::cerr << message;
  if (!message.empty() && message.back() != '\n') std::cerr << "\n";
  return exit_bad_input;
}

/// Prints each better plan's cost as it is found (anytime mode) on stderr.
class ProgressObserver final : public search::Observer {
 public:
  explicit ProgressObserver(bool verbose) : verbose_(verbose) {}
  void on_plan(const std::vector<task::OperatorId>& plan, std::int64_t cost) override {
    if (verbose_) std::cerr << "plan found: " << plan.size() << " steps, cost " << cost << "\n";
  }
  void on_message(const std::string& text) override {
    if (verbose_) std::cerr << text << "\n";
  }

 private:
  bool verbose_;
};

std::string ipc_plan(const task::Task& task, const search::SearchResult& result) {
  std::string text;
  for (task::OperatorId o : result.plan) text += task.operator_label(o) + "\n";
  text +=
      "; cost = " + std::to_string(result.cost) + (task.has_action_costs() ? " (general cost)" : " (unit cost)") + "\n";
  return text;
}

int list_engines() {
  for (const search::EngineInfo& e : search::engines()) {
    std::cout << std::left << std::setw(10) << e.name << " " << e.description;
    std::cout << " [" << (e.optimal ? "optimal" : "satisficing") << (e.action_costs ? ", action costs" : "") << "]\n";
  }
  return exit_ok;
}

int run_solve(const SolveOptions& options) {
  if (options.list_engines) return list_engines();
  if (options.domain.empty() || options.problem.empty())
    return bad_input(options, "plan-solve solve: error: DOMAIN and PROBLEM are required (or --list-engines)");
  const auto start = Clock::now();
  pddl::Diagnostics diagnostics;
  const std::optional<pddl::Domain> domain = pddl::parse_domain_file(options.domain, diagnostics);
  if (!domain) return bad_input(options, diagnostics.format());
  const std::optional<pddl::Problem> problem = pddl::parse_problem_file(options.problem, *domain, diagnostics);
  if (!problem) return bad_input(options, diagnostics.format());

  task::Task task;
  task::GroundingStatistics grounding;
  task::GroundingOptions grounding_options;
  if (options.time_limit > 0)  // grounding counts against the limit, and stops when it uses it up
    grounding_options.stop = [start, limit = options.time_limit] { return seconds_since(start) >= limit; };
  bool grounding_timed_out = false;
  try {
    task = task::ground(*domain, *problem, grounding_options, &grounding);
  } catch (const task::TimeLimitError&) {
    grounding_timed_out = true;
  } catch (const pddl::PddlError& e) {
    return bad_input(options, e.diagnostics().format());
  } catch (const std::length_error& e) {
    return bad_input(options, std::string("plan-solve solve: error: ") + e.what());
  }

  ProgressObserver observer(!options.json && !options.quiet);
  search::SearchOptions search_options;
  search_options.engine = options.engine;
  if (options.time_limit > 0) {
    const double used = seconds_since(start);
    search_options.limits.time_seconds = std::max(1e-3, options.time_limit - used);
  }
  search_options.limits.memory_mib = options.memory_limit_mib;
  search_options.width = options.width;
  search_options.heuristic = options.heuristic;
  search_options.weight = options.weight;
  search_options.anytime = options.anytime;
  search_options.observer = &observer;
  search::SearchResult result;
  if (grounding_timed_out) {
    result.status = search::Status::time_limit;
    result.engine = options.engine;
    result.message = "time limit reached during grounding";
  } else {
    result = search::solve(task, search_options);
  }
  const double total = seconds_since(start);

  const std::string plan_text = result.status == search::Status::solved ? ipc_plan(task, result) : "";
  if (!options.plan_file.empty() && result.status == search::Status::solved) {
    try {
      write_file(options.plan_file, plan_text);
    } catch (const std::exception& e) {
      return bad_input(options, std::string("plan-solve solve: error: ") + e.what());
    }
  }
  const search::Statistics& s = result.statistics;
  if (options.json) {
    nlohmann::json plan = nlohmann::json::array();
    for (task::OperatorId o : result.plan) plan.push_back(task.operator_label(o));
    nlohmann::json out{{"status", search::to_string(result.status)},
                       {"engine", result.engine},
                       {"message", result.message},
                       {"plan", plan},
                       {"plan_length", result.plan.size()},
                       {"cost", result.cost},
                       {"action_costs", task.has_action_costs()},
                       {"statistics",
                        {{"expanded", s.expanded},
                         {"generated", s.generated},
                         {"evaluated", s.evaluated},
                         {"pruned", s.pruned},
                         {"search_seconds", s.search_seconds},
                         {"grounding_seconds", grounding.total_seconds},
                         {"total_seconds", total},
                         {"peak_memory_bytes", s.peak_memory_bytes},
                         {"peak_resident_bytes", s.peak_resident_bytes},
                         {"states", s.states},
                         {"bytes_per_state", s.bytes_per_state},
                         {"bytes_per_node", s.bytes_per_node},
                         {"operators", task.num_operators()},
                         {"facts", task.num_facts()}}}};
    if (result.status != search::Status::solved) out["plan"] = nullptr;
    std::cout << out.dump(2) << "\n";
  } else {
    if (result.status == search::Status::solved && options.plan_file.empty()) std::cout << plan_text;
    std::ostringstream stats;
    stats << "status: " << search::to_string(result.status) << " (engine " << result.engine << ")\n";
    if (!result.message.empty()) stats << "message: " << result.message << "\n";
    stats << "expanded: " << s.expanded << "\ngenerated: " << s.generated << "\nevaluated: " << s.evaluated
          << "\nsearch time: " << s.search_seconds << " s\ntotal time: " << total
          << " s\npeak memory: " << (s.peak_memory_bytes + 1023) / 1024 << " KiB\n"
          << "states: " << s.states << " (" << static_cast<long>(s.bytes_per_state) << " bytes per state, "
          << static_cast<long>(s.bytes_per_node) << " per node)\n";
    if (result.status == search::Status::solved)
      stats << "plan length: " << result.plan.size() << "\nplan cost: " << result.cost << "\n";
    if (!options.quiet || result.status != search::Status::solved) std::cerr << stats.str();
  }
  return exit_code_for(result.status);
}

}  // namespace

Command solve_command() {
  return {"solve",
          "Find a plan (exit 0 solved, 4 unsolvable, 10 no plan found by an incomplete engine, 5 time limit, 6 memory "
          "limit, 3 unsupported, 2 bad input)",
          [](CLI::App& app) -> Runner {
            auto options = std::make_shared<SolveOptions>();
            app.add_option("domain", options->domain, "PDDL domain file");
            app.add_option("problem", options->problem, "PDDL problem file");
            app.add_option("--engine", options->engine, "search engine (see --list-engines)");
            app.add_option("--time-limit", options->time_limit, "time limit in seconds (parsing included)")
                ->check(CLI::PositiveNumber);
            app.add_option("--memory-limit", options->memory_limit_mib, "memory limit of the search in MiB")
                ->check(CLI::PositiveNumber);
            app.add_option("--plan-file", options->plan_file, "write the plan to FILE instead of stdout");
            app.add_flag("--json", options->json, "print status, plan and statistics as one JSON document");
            app.add_flag("--anytime", options->anytime, "keep improving the plan's cost until the time limit");
            app.add_option("--width", options->width, "k of IW(k) / SIW(k): 1 or 2");
            app.add_option("--heuristic", options->heuristic, "ff, add, max, lmcut, goalcount, blind");
            app.add_option("--weight", options->weight, "weight of weighted A* (at least 1)");
            app.add_flag("--list-engines", options->list_engines, "list the engines and exit");
            app.add_flag("--quiet", options->quiet, "print statistics only when no plan was found");
            return [options]() -> int { return run_solve(*options); };
          }};
}

}  // namespace artiplan::cli
