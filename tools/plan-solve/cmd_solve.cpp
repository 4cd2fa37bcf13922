// plan-solve solve: parse, ground and solve a problem; the plan in IPC format, statistics on stderr or in JSON.

#include <algorithm>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "artiplan/planner.hpp"
#include "commands.hpp"

namespace artiplan::cli {

namespace {

struct SolveOptions {
  std::string domain;
  std::string problem;
  std::string engine = "auto";
  double time_limit = 0;  // 0: none
  std::size_t memory_limit_mib = 0;
  std::string plan_file;
  bool json = false;
  bool anytime = false;
  bool whole_task = false;
  /// Engine options as written, (name, value) in the order given: the generated flags, then --option.
  std::vector<std::pair<std::string, std::string>> engine_option_texts;
  std::vector<std::string> generic_options;  ///< --option NAME=VALUE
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

// The engine options as typed values, checked against the registry; an error message, or nothing.
std::optional<std::string> read_engine_options(const SolveOptions& options, search::EngineOptions& into) {
  std::vector<std::pair<std::string, std::string>> texts = options.engine_option_texts;
  for (const std::string& assignment : options.generic_options) {
    const std::size_t equals = assignment.find('=');
    if (equals == std::string::npos || equals == 0) return "--option takes NAME=VALUE (got '" + assignment + "')";
    texts.emplace_back(assignment.substr(0, equals), assignment.substr(equals + 1));
  }
  for (const auto& [name, text] : texts) {
    if (into.contains(name)) return "option '" + name + "' given twice";
    if (std::string problem = search::set_option_from_text(options.engine, name, text, into); !problem.empty())
      return problem;
  }
  if (std::string problem = search::check_engine_options(options.engine, into); !problem.empty()) return problem;
  return std::nullopt;
}

// One flag --NAME for every option name some engine declares, its help generated from the registry: what it
// does, the values it takes and the engines that take it (with their defaults).
void add_engine_option_flags(CLI::App& app, const std::shared_ptr<SolveOptions>& options) {
  std::vector<std::string> names;
  for (const search::EngineInfo& e : search::engines())
    for (const search::OptionInfo& o : e.options)
      if (std::find(names.begin(), names.end(), o.name) == names.end()) names.push_back(o.name);
  for (const std::string& name : names) {
    std::string help, values, takers;
    for (const search::EngineInfo& e : search::engines()) {
      const search::OptionInfo* o = e.option(name);
      if (o == nullptr) continue;
      if (help.empty()) {
        help = o->help;
        values = option_values_text(*o);
      }
      takers += (takers.empty() ? "" : ", ") + e.name + " (default " + search::to_string(o->default_value) + ")";
    }
    app.add_option_function<std::string>(
           "--" + name,
           [options, name](const std::string& text) { options->engine_option_texts.emplace_back(name, text); },
           help + "; " + values + "; engines: " + takers)
        ->type_name("VALUE");
  }
}

int run_solve(const SolveOptions& options) {
  if (options.list_engines) return print_engines(false);
  search::EngineOptions engine_options;
  if (const auto problem = read_engine_options(options, engine_options))
    return bad_input(options, "plan-solve solve: error: " + *problem);
  if (options.domain.empty() || options.problem.empty())
    return bad_input(options, "plan-solve solve: error: DOMAIN and PROBLEM are required (or --list-engines)");
  Budget budget;
  if (options.time_limit > 0) budget.time_seconds = options.time_limit;  // counted from parsing
  budget.memory_mib = options.memory_limit_mib;
  Planner planner = Planner::from_files(options.domain, options.problem, budget);
  if (!planner.loaded().ok()) return bad_input(options, planner.loaded().message);
  if (!options.json && !options.quiet) std::cerr << planner.diagnostics().format();

  ProgressObserver observer(!options.json && !options.quiet);
  search::SearchOptions search_options;
  search_options.engine = options.engine;
  search_options.engine_options = std::move(engine_options);
  search_options.anytime = options.anytime;
  search_options.decompose = !options.whole_task;
  search_options.observer = &observer;
  const Outcome outcome = planner.solve(search_options);
  if (outcome.code == Code::bad_input) return bad_input(options, outcome.message);

  const std::string plan_text = outcome.solved() ? outcome.to_ipc() : "";
  if (!options.plan_file.empty() && outcome.solved()) {
    try {
      write_file(options.plan_file, plan_text);
    } catch (const std::exception& e) {
      return bad_input(options, std::string("plan-solve solve: error: ") + e.what());
    }
  }
  const search::Statistics& s = outcome.statistics;
  const std::string status = outcome.status ? search::to_string(*outcome.status) : to_string(outcome.code);
  const bool have_task = planner.grounded();
  if (options.json) {
    nlohmann::json plan = nlohmann::json::array();
    for (const plan::PlanStep& step : outcome.plan) plan.push_back(step.str());
    nlohmann::json out{{"status", status},
                       {"code", exit_code(outcome.code)},
                       {"engine", outcome.engine.empty() ? options.engine : outcome.engine},
                       {"message", outcome.message},
                       {"plan", plan},
                       {"plan_length", outcome.plan.size()},
                       {"cost", outcome.cost},
                       {"action_costs", outcome.action_costs},
                       {"statistics",
                        {{"expanded", s.expanded},
                         {"generated", s.generated},
                         {"evaluated", s.evaluated},
                         {"pruned", s.pruned},
                         {"parse_seconds", outcome.timings.parse_seconds},
                         {"grounding_seconds", outcome.timings.ground_seconds},
                         {"search_seconds", outcome.timings.search_seconds},
                         {"total_seconds", outcome.timings.total_seconds},
                         {"peak_memory_bytes", s.peak_memory_bytes},
                         {"peak_resident_bytes", s.peak_resident_bytes},
                         {"process_peak_resident_bytes", process_peak_resident_bytes()},
                         {"states", s.states},
                         {"bytes_per_state", s.bytes_per_state},
                         {"bytes_per_node", s.bytes_per_node},
                         {"operators", have_task ? planner.task().num_operators() : 0},
                         {"facts", have_task ? planner.task().num_facts() : 0}}}};
    if (!outcome.solved()) out["plan"] = nullptr;
    nlohmann::json warnings = nlohmann::json::array();
    for (const pddl::Diagnostic& d : planner.diagnostics().all())
      if (d.severity == pddl::Severity::warning) warnings.push_back(d.location.str() + ": " + d.message);
    out["warnings"] = warnings;
    std::cout << out.dump(2) << "\n";
  } else {
    if (outcome.solved() && options.plan_file.empty()) std::cout << plan_text;
    std::ostringstream stats;
    stats << "status: " << status << " (engine " << (outcome.engine.empty() ? options.engine : outcome.engine) << ")\n";
    if (!outcome.message.empty()) stats << "message: " << outcome.message << "\n";
    stats << "expanded: " << s.expanded << "\ngenerated: " << s.generated << "\nevaluated: " << s.evaluated
          << "\nsearch time: " << outcome.timings.search_seconds << " s\ntotal time: " << outcome.timings.total_seconds
          << " s\npeak memory: " << (s.peak_memory_bytes + 1023) / 1024 << " KiB\n"
          << "states: " << s.states << " (" << static_cast<long>(s.bytes_per_state) << " bytes per state, "
          << static_cast<long>(s.bytes_per_node) << " per node)\n";
    if (outcome.solved()) stats << "plan length: " << outcome.plan.size() << "\nplan cost: " << outcome.cost << "\n";
    if (!options.quiet || !outcome.solved()) std::cerr << stats.str();
  }
  return exit_code(outcome.code);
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
            app.add_option("--engine", options->engine, "search engine (see plan-solve engines)");
            app.add_option("--time-limit", options->time_limit, "time limit in seconds (parsing included)")
                ->check(CLI::PositiveNumber);
            app.add_option("--memory-limit", options->memory_limit_mib, "memory limit of the search in MiB")
                ->check(CLI::PositiveNumber);
            app.add_option("--plan-file", options->plan_file, "write the plan to FILE instead of stdout");
            app.add_flag("--json", options->json, "print status, plan and statistics as one JSON document");
            app.add_flag("--anytime", options->anytime,
                         "any engine: keep improving the plan's cost until the time limit");
            add_engine_option_flags(app, options);
            app.add_flag("--whole-task", options->whole_task,
                         "search the task as a whole, not as independent parts (when it splits into some)");
            app.add_option("--option", options->generic_options,
                           "an option of the engine as NAME=VALUE (repeatable); 'plan-solve engines' lists them")
                ->type_name("NAME=VALUE");
            app.add_flag("--list-engines", options->list_engines, "list the engines and exit");
            app.add_flag("--quiet", options->quiet, "print statistics only when no plan was found");
            return [options]() -> int { return run_solve(*options); };
          }};
}

}  // namespace artiplan::cli
