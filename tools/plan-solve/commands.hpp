#pragma once
// One registration function per subcommand file (cmd_*.cpp).
#include "common.hpp"

namespace artiplan::cli {
Command ground_command();
Command solve_command();
Command engines_command();
/// The engine table on stdout (as JSON with `json`); shared by `engines` and `solve --list-engines`.
int print_engines(bool json);
Command calibrate_command();
Command validate_command();
Command generate_command();
std::vector<Command> perception_commands();  // render, perceive
Command targets_command();
Command run_command();
}  // namespace artiplan::cli
