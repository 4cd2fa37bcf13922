#pragma once
// Planning in a few lines: parse (files or strings) -> ground -> solve -> a Plan.
//
//   artiplan::Plan plan = artiplan::plan_files("domain.pddl", "problem.pddl");
//   if (plan.solved()) for (const auto& step : plan.steps) std::cout << step.text() << "\n";
//
// Nothing here is global: any number of planners may run at once in one process (one per thread).
// Bad PDDL throws pddl::PddlError (with every diagnostic, file:line:column); every search outcome
// (unsolvable, limits, unsupported) comes back as Plan::status instead.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "artiplan/search/search.hpp"

namespace artiplan {

struct PlanStep {
  std::string action;
  std::vector<std::string> arguments;
  /// "(action arg1 arg2)", one line of an IPC plan file.
  [[nodiscard]] std::string text() const;
};

struct Plan {
  search::Status status = search::Status::unsupported;
  std::vector<PlanStep> steps;
  std::int64_t cost = 0;
  bool action_costs = false;     ///< whether cost is a total-cost metric (else it is the plan length)
  search::Statistics statistics; ///< total_seconds includes parsing and grounding
  std::string engine;            ///< the engine that produced it
  std::string message;           ///< why, when not solved
  [[nodiscard]] bool solved() const { return status == search::Status::solved; }
  /// The plan in IPC format: one step per line and a final "; cost = N (unit cost|general cost)" comment.
  [[nodiscard]] std::string to_ipc() const;
};

/// Parses, grounds and solves. `options` selects the engine, limits, observer and pruner.
Plan plan_files(const std::string& domain_path, const std::string& problem_path,
                const search::SearchOptions& options = {});
Plan plan_strings(std::string_view domain_text, std::string_view problem_text,
                  const search::SearchOptions& options = {});

}  // namespace artiplan
