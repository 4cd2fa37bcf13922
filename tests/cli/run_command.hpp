#pragma once
// Runs plan-solve with arguments and captures its exit code, stdout and stderr (for CLI tests).
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace artiplan::testing {

/// The bundled articulated-object domains and problems.
inline const std::string kArticulatedDomains = std::string(ARTIPLAN_SOURCE_DIR) + "/domains/articulated/";

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// `arguments` is pasted into a shell command line after the plan-solve path: quote what needs quoting.
inline CommandResult run_plan_solve(const std::string& arguments) {
  static int counter = 0;
  const auto dir = std::filesystem::temp_directory_path() /
                   ("artiplan-cli-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  std::filesystem::create_directories(dir);
  const std::string command = std::string("'") + PLAN_SOLVE + "' " + arguments + " >'" + (dir / "out").string() +
                              "' 2>'" + (dir / "err").string() + "' </dev/null";
  const int status = std::system(command.c_str());
  CommandResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = slurp(dir / "out");
  result.err = slurp(dir / "err");
  std::filesystem::remove_all(dir);
  return result;
}

}  // namespace artiplan::testing
