#pragma once
// How every artiplan call ends: one code per outcome, stable across releases. The code's number is also the
// exit code of plan-solve (docs/cli.md prints the same table), so a script and a library caller read one value.

namespace artiplan {

enum class Code : int {
  ok = 0,            ///< solved, valid, written
  invalid_plan = 1,  ///< a plan given to the validator is not valid
  bad_input = 2,     ///< unreadable file, PDDL/JSON/plan syntax or semantic error, bad option
  unsupported = 3,   ///< the input uses a feature the chosen engine or module does not support
  unsolvable = 4,    ///< proven unsolvable (a complete engine exhausted the space)
  time_limit = 5,    ///< the time limit was reached without a plan
  memory_limit = 6,  ///< the memory limit was reached without a plan
  perception = 7,    ///< an image could not be read as a configuration (missing tag, ambiguity, ...)
  unreachable = 8,   ///< an arm pose of the plan cannot be reached or executed
  aborted = 9,       ///< execution aborted (replanning budget spent before the goal was seen)
  not_found = 10,    ///< an incomplete engine found no plan: not a proof that none exists
  internal = 70,     ///< a bug: please report it
};

/// A short lower-case name: "ok", "bad input", "time limit", ...
const char* to_string(Code code);

/// The process exit code for `code` (its number).
constexpr int exit_code(Code code) {
  return static_cast<int>(code);
}

}  // namespace artiplan
