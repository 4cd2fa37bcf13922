#pragma once
// One registration function per subcommand file (cmd_*.cpp).
#include "artiplan/search/registry.hpp"
#include "common.hpp"

namespace artiplan::cli {
Command ground_command();
Command solve_command();
Command engines_command();
/// The engine table on stdout (as JSON with `json`); shared by `engines` and `solve --list-engines`.
int print_engines(bool json);
/// The values an engine option accepts, for help texts: "integer 1..2", "ff|add|max", "true or false".
std::string option_values_text(const search::OptionInfo& option);
Command calibrate_command();
Command validate_command();
Command generate_command();
std::vector<Command> perception_commands();  // render, perceive
Command targets_command();
Command run_command();
}  // namespace artiplan::cli
