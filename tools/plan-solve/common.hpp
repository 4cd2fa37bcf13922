#pragma once
// Shared pieces of the plan-solve subcommands: exit codes, the command registry, domain lookup.

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "artiplan/search/search.hpp"

namespace artiplan::cli {

/// Documented exit codes (docs/cli.md). Every subcommand uses these.
enum ExitCode : int {
  exit_ok = 0,            ///< success (solved, valid, written)
  exit_invalid_plan = 1,  ///< validate: the plan is not valid
  exit_bad_input = 2,     ///< unreadable file, PDDL/JSON error, bad option
  exit_unsupported = 3,   ///< the input uses a feature the chosen engine or module does not support
  exit_unsolvable = 4,    ///< proven unsolvable
  exit_time_limit = 5,    ///< time limit reached without a plan
  exit_memory_limit = 6,  ///< memory limit reached without a plan
  exit_perception = 7,    ///< the image could not be read as a configuration (missing tag, ambiguity, ...)
  exit_unreachable = 8,   ///< an arm pose of the plan cannot be reached
  exit_aborted = 9,       ///< run: execution aborted (replan budget exhausted, goal not reached)
  exit_not_found = 10,    ///< an incomplete engine (iw, siw) found no plan: not a proof, try a complete one
  exit_internal = 70,     ///< a bug: please report
};

/// A subcommand registers its options on `app` and returns the function that runs it.
using Runner = std::function<int()>;
using Registration = std::function<Runner(CLI::App& subcommand)>;

struct Command {
  std::string name;
  std::string description;
  Registration registration;
};

/// Directory of the bundled domains (domains/ of the source tree, or the installed copy; $ARTIPLAN_DOMAINS wins).
/// The documented exit code of a search outcome (exit_ok for solved).
int exit_code_for(search::Status status);

std::string domains_directory();
/// A bundled data folder ("robots", "data"): in the source tree, or the installed copy under share/artiplan.
std::string bundled_directory(const std::string& name);

/// Reads a whole file; throws std::runtime_error("cannot read PATH: reason") when it cannot.
std::string read_file(const std::string& path);
/// Writes a file atomically (temporary + rename); throws std::runtime_error on failure.
void write_file(const std::string& path, const std::string& text);

}  // namespace artiplan::cli
