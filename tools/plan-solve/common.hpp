#pragma once
// Shared pieces of the plan-solve subcommands: exit codes, the command registry, domain lookup.

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "artiplan/outcome.hpp"

namespace artiplan::cli {

/// Exit codes: the numbers of artiplan::Code (artiplan/outcome.hpp is the one table; docs/cli.md prints it).
inline constexpr int exit_ok = exit_code(Code::ok);
inline constexpr int exit_invalid_plan = exit_code(Code::invalid_plan);
inline constexpr int exit_bad_input = exit_code(Code::bad_input);
inline constexpr int exit_unsupported = exit_code(Code::unsupported);
inline constexpr int exit_unsolvable = exit_code(Code::unsolvable);
inline constexpr int exit_time_limit = exit_code(Code::time_limit);
inline constexpr int exit_memory_limit = exit_code(Code::memory_limit);
inline constexpr int exit_perception = exit_code(Code::perception);
inline constexpr int exit_unreachable = exit_code(Code::unreachable);
inline constexpr int exit_aborted = exit_code(Code::aborted);
inline constexpr int exit_not_found = exit_code(Code::not_found);
inline constexpr int exit_internal = exit_code(Code::internal);

/// A subcommand registers its options on `app` and returns the function that runs it.
using Runner = std::function<int()>;
using Registration = std::function<Runner(CLI::App& subcommand)>;

struct Command {
  std::string name;
  std::string description;
  Registration registration;
};

/// Directory of the bundled domains (domains/ of the source tree, or the installed copy; $ARTIPLAN_DOMAINS wins).
/// Tunes the C allocator for one planning run: freed memory is kept for the next phase instead of going back to
/// the system and being faulted in again (parse -> ground -> search; 20-40 % of a large task's time otherwise).
/// Call once, first thing in main. Does nothing where the C library has no such settings.
void keep_freed_memory_for_reuse();

/// The largest resident set this process has had so far, in bytes (0 where it cannot be read).
std::size_t process_peak_resident_bytes();

std::string domains_directory();
/// A bundled data folder ("robots", "data"): in the source tree, or the installed copy under share/artiplan.
std::string bundled_directory(const std::string& name);

/// Reads a whole file; throws std::runtime_error("cannot read PATH: reason") when it cannot.
std::string read_file(const std::string& path);
/// Writes a file atomically (temporary + rename); throws std::runtime_error on failure.
void write_file(const std::string& path, const std::string& text);

}  // namespace artiplan::cli
