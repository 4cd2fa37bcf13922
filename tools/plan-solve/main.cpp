// plan-solve: the command-line front end over every artiplan module that was built. The same file makes
// plan-solve-robot (ARTIPLAN_ROBOT_SIDE), which holds the commands that need OpenCV, urdfdom or Eigen; plan-solve
// hands those commands on to it, so that planning never loads them.

#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <exception>
#include <filesystem>
#include <iostream>
#include <map>
#include <string_view>
#include <vector>

#include "commands.hpp"

using namespace artiplan::cli;

namespace {

#ifdef ARTIPLAN_HAVE_ROBOT_SIDE
constexpr std::array<std::string_view, 5> robot_side_commands{"render", "perceive", "calibrate", "targets", "run"};

/// Replaces this process by plan-solve-robot (next to this executable) with the same arguments; returns only
/// when that fails.
int hand_on(int argc, char** argv) {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  const std::filesystem::path robot =
      (error ? std::filesystem::path(argv[0]).parent_path() : self.parent_path()) / "plan-solve-robot";
  std::vector<char*> arguments(argv, argv + argc);
  arguments.push_back(nullptr);
  const std::string path = robot.string();
  arguments[0] = const_cast<char*>(path.c_str());
  ::execv(path.c_str(), arguments.data());
  std::cerr << "plan-solve: error: '" << argv[1] << "' is a robot-side command of " << path
            << ", which cannot be started: " << std::strerror(errno) << "\n";
  return exit_unsupported;
}
#endif

}  // namespace

int main(int argc, char** argv) {
  artiplan::cli::keep_freed_memory_for_reuse();
#ifdef ARTIPLAN_HAVE_ROBOT_SIDE
  if (argc > 1)
    for (std::string_view command : robot_side_commands)
      if (command == argv[1]) return hand_on(argc, argv);
#endif
  CLI::App app{"artiplan " ARTIPLAN_VERSION
               ": classical planning for articulated-object manipulation (PDDL front end, grounder, search engines, "
               "validator, perception, Baxter kinematics)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", ARTIPLAN_VERSION);
#ifdef ARTIPLAN_HAVE_ROBOT_SIDE
  app.footer(
      "Robot-side commands (run by plan-solve-robot): render, perceive, calibrate, targets, run. "
      "See 'plan-solve COMMAND --help'.");
#endif

  std::vector<Command> commands;
#ifdef ARTIPLAN_CMD_GROUND
  commands.push_back(ground_command());
#endif
#ifdef ARTIPLAN_CMD_SOLVE
  commands.push_back(solve_command());
#endif
#ifdef ARTIPLAN_CMD_ENGINES
  commands.push_back(engines_command());
#endif
#ifdef ARTIPLAN_CMD_VALIDATE
  commands.push_back(validate_command());
#endif
#ifdef ARTIPLAN_CMD_GENERATE
  commands.push_back(generate_command());
#endif
#ifdef ARTIPLAN_CMD_PERCEPTION
  for (Command& c : perception_commands()) commands.push_back(std::move(c));
#endif
#ifdef ARTIPLAN_CMD_CALIBRATE
  commands.push_back(calibrate_command());
#endif
#ifdef ARTIPLAN_CMD_TARGETS
  commands.push_back(targets_command());
#endif
#ifdef ARTIPLAN_CMD_RUN
  commands.push_back(run_command());
#endif

  std::map<CLI::App*, Runner> runners;
  for (Command& command : commands) {
    CLI::App* sub = app.add_subcommand(command.name, command.description);
    runners[sub] = command.registration(*sub);
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? exit_ok : exit_bad_input;
  }
  try {
    for (auto& [sub, run] : runners)
      if (sub->parsed()) return run();
  } catch (const std::bad_alloc&) {
    std::cerr << "plan-solve: error: out of memory\n";
    return exit_memory_limit;
  } catch (const std::exception& e) {
    std::cerr << "plan-solve: internal error: " << e.what() << "\n";
    return exit_internal;
  }
  return exit_bad_input;
}
