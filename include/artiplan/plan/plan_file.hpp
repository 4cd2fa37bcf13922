#pragma once
// Plans in IPC format: one `(action arg ...)` per line, `;` comments, blank lines, optional `N:` step
// prefixes and optional trailing `[duration]`; names are case-insensitive (stored lower-case).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "artiplan/pddl/diagnostics.hpp"

namespace artiplan::plan {

/// One step of a plan as written: the action's name and its arguments, lower-case.
struct PlanStep {
  std::string action;
  std::vector<std::string> arguments;
  pddl::Location location;  ///< where the step's '(' was written (unknown for steps built in code)

  /// "(action arg1 arg2)"
  [[nodiscard]] std::string str() const;
  friend bool operator==(const PlanStep& a, const PlanStep& b) {
    return a.action == b.action && a.arguments == b.arguments;
  }
};

using Plan = std::vector<PlanStep>;

/// Parses plan text. Returns nothing when there were errors; each one is in `diagnostics` with
/// file:line:column.
std::optional<Plan> parse_plan(std::string_view text, std::string_view file_name, pddl::Diagnostics& diagnostics);

/// Reads and parses a plan file; a file that cannot be read is reported as an error at "path".
std::optional<Plan> parse_plan_file(const std::string& path, pddl::Diagnostics& diagnostics);

/// The plan in IPC format, one step a line (parse_plan(write_plan(p)) == p).
std::string write_plan(const Plan& plan);

}  // namespace artiplan::plan
