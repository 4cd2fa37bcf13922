// plan-solve: the command-line front end over every artiplan module that was built.

#include <exception>
#include <iostream>
#include <map>

#include "commands.hpp"

using namespace artiplan::cli;

int main(int argc, char** argv) {
  CLI::App app{"artiplan " ARTIPLAN_VERSION
               ": classical planning for articulated-object manipulation (PDDL front end, grounder, search engines, "
               "validator, perception, Baxter kinematics)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", ARTIPLAN_VERSION);

  std::vector<Command> commands;
#ifdef ARTIPLAN_CMD_GROUND
  commands.push_back(ground_command());
#endif
#ifdef ARTIPLAN_CMD_SOLVE
  commands.push_back(solve_command());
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
