// plan-solve ground: parses and grounds a task and prints its statistics (text or JSON).

#include <chrono>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "artiplan/pddl/parser.hpp"
#include "artiplan/task/grounder.hpp"
#include "commands.hpp"

namespace artiplan::cli {

namespace {
struct GroundCommandOptions {
  std::string domain;
  std::string problem;
  bool json = false;
  bool no_mutex = false;
  bool no_merge = false;
  bool no_value_maps = false;
};

/// The parser reports refused constructs as "... is not supported"; those exit 3, other errors 2.
bool mentions_unsupported(const pddl::Diagnostics& diagnostics) {
  for (const pddl::Diagnostic& d : diagnostics.all())
    if (d.severity == pddl::Severity::error && d.message.find("not supported") != std::string::npos) return true;
  return false;
}

int report(const pddl::Diagnostics& diagnostics, bool unsupported_construct) {
  std::cerr << diagnostics.format();
  return unsupported_construct ? exit_unsupported : exit_bad_input;
}

std::uint32_t bits_for(std::uint32_t values) {
  std::uint32_t bits = 0;
  while ((1ULL << bits) < values) ++bits;
  return bits;
}

int run_ground(const GroundCommandOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  pddl::Diagnostics diagnostics;
  std::optional<pddl::Domain> domain = pddl::parse_domain_file(options.domain, diagnostics);
  if (!domain) return report(diagnostics, mentions_unsupported(diagnostics));
  std::optional<pddl::Problem> problem = pddl::parse_problem_file(options.problem, *domain, diagnostics);
  if (!problem) return report(diagnostics, mentions_unsupported(diagnostics));
  if (!diagnostics.all().empty()) std::cerr << diagnostics.format();  // warnings
  const double parse_seconds = std::chrono::duration<double>(Clock::now() - start).count();

  task::GroundingOptions grounding;
  grounding.find_mutex_groups = !options.no_mutex;
  grounding.merge_duplicate_operators = !options.no_merge;
  grounding.value_maps = !options.no_value_maps;
  task::GroundingStatistics statistics;
  std::optional<task::Task> grounded;
  try {
    grounded.emplace(task::ground(*domain, *problem, grounding, &statistics));
  } catch (const task::UnsupportedError& e) {
    return report(e.diagnostics(), true);
  } catch (const pddl::PddlError& e) {
    return report(e.diagnostics(), false);
  } catch (const std::length_error& e) {
    std::cerr << "plan-solve ground: error: " << e.what() << "\n";
    return exit_unsupported;
  }
  const task::Task& t = *grounded;

  std::size_t derived_facts = 0;
  for (std::size_t f = 0; f < t.num_facts(); ++f) derived_facts += t.fact(static_cast<task::FactId>(f)).derived ? 1 : 0;
  std::map<std::uint32_t, std::size_t> domain_sizes;  // size -> number of variables
  std::uint64_t state_bits = 0;
  for (const task::Variable& v : t.variables()) {
    ++domain_sizes[v.domain_size()];
    state_bits += bits_for(v.domain_size());
  }

  if (options.json) {
    nlohmann::json sizes = nlohmann::json::object();
    for (const auto& [size, count] : domain_sizes) sizes[std::to_string(size)] = count;
    nlohmann::json out{{"domain", t.domain_name()},
                       {"problem", t.problem_name()},
                       {"facts", t.num_facts()},
                       {"derived_facts", derived_facts},
                       {"variables", t.num_variables()},
                       {"variable_domain_sizes", sizes},
                       {"mutex_groups", statistics.mutex_groups},
                       {"state_bits", state_bits},
                       {"operators", t.num_operators()},
                       {"conditional_effects", t.num_conditional_effects()},
                       {"explicit_conditional_effects", t.num_explicit_effects()},
                       {"value_map_effects", t.num_value_map_effects()},
                       {"value_map_lists", t.num_value_map_lists()},
                       {"stored_value_map_effects", t.num_stored_value_map_effects()},
                       {"value_maps", t.num_value_maps()},
                       {"task_bytes", t.memory_bytes()},
                       {"axioms", t.num_axioms()},
                       {"axiom_layers", t.num_axiom_layers()},
                       {"goal_literals", t.goal().size()},
                       {"action_costs", t.has_action_costs()},
                       {"relaxed_reachable_facts", statistics.relaxed_reachable_facts},
                       {"static_facts", statistics.static_facts},
                       {"pruned_operators", statistics.pruned_operators},
                       {"duplicate_operators", statistics.duplicate_operators},
                       {"compiled_disjunctions", statistics.compiled_disjunctions},
                       {"invariant_candidates", statistics.invariant_candidates},
                       {"times",
                        {{"parse", parse_seconds},
                         {"normalize", statistics.normalize_seconds},
                         {"ground", statistics.ground_seconds},
                         {"mutex", statistics.mutex_seconds},
                         {"total_grounding", statistics.total_seconds}}}};
    std::cout << out.dump(2) << "\n";
    return exit_ok;
  }
  std::cout << "task " << t.domain_name() << " / " << t.problem_name() << "\n";
  std::cout << "facts: " << t.num_facts() << " (" << derived_facts << " derived; " << statistics.static_facts
            << " static facts evaluated away)\n";
  std::cout << "variables: " << t.num_variables() << " (" << statistics.mutex_groups << " mutex groups), " << state_bits
            << " bits per state\n";
  std::cout << "variable domain sizes:";
  for (auto it = domain_sizes.rbegin(); it != domain_sizes.rend(); ++it)
    std::cout << " " << it->first << "x" << it->second;
  std::cout << "\n";
  std::cout << "operators: " << t.num_operators() << " (" << statistics.pruned_operators << " pruned, "
            << statistics.duplicate_operators << " duplicates merged)\n";
  std::cout << "conditional effects: " << t.num_conditional_effects() << " (" << t.num_explicit_effects()
            << " explicit, the rest from value maps)\n";
  std::cout << "value maps: " << t.num_value_map_effects() << " (variable, map) entries over the operators, "
            << t.num_stored_value_map_effects() << " stored in " << t.num_value_map_lists() << " lists, "
            << t.num_value_maps() << " distinct tables\n";
  std::cout << "task memory: " << t.memory_bytes() << " bytes\n";
  std::cout << "axioms: " << t.num_axioms() << " in " << t.num_axiom_layers() << " layers\n";
  std::cout << "goal literals: " << t.goal().size() << "\n";
  std::cout << "action costs: " << (t.has_action_costs() ? "yes" : "no") << "\n";
  std::cout.setf(std::ios::fixed);
  std::cout.precision(4);
  std::cout << "time: parse " << parse_seconds << " s, normalise " << statistics.normalize_seconds << " s, ground "
            << statistics.ground_seconds << " s, mutex " << statistics.mutex_seconds << " s, total grounding "
            << statistics.total_seconds << " s\n";
  return exit_ok;
}
}  // namespace

Command ground_command() {
  return {"ground", "Ground a task and print its statistics (facts, variables, operators, effects, axioms, times)",
          [](CLI::App& app) -> Runner {
            auto options = std::make_shared<GroundCommandOptions>();
            app.add_option("domain", options->domain, "PDDL domain file")->required();
            app.add_option("problem", options->problem, "PDDL problem file")->required();
            app.add_flag("--json", options->json, "print the statistics as JSON");
            app.add_flag("--no-mutex", options->no_mutex, "skip the mutex analysis (every fact a binary variable)");
            app.add_flag("--no-merge", options->no_merge, "keep operators that duplicate another one");
            app.add_flag("--no-value-maps", options->no_value_maps,
                         "ground shift effects one conditional effect per instance, not as value maps");
            return [options]() -> int { return run_ground(*options); };
          }};
}

}  // namespace artiplan::cli
