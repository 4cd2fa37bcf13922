#pragma once
// Parsing PDDL text into the AST, with semantic checks (names, arities, types, requirements).

#include <optional>
#include <string>
#include <string_view>

#include "artiplan/pddl/ast.hpp"
#include "artiplan/pddl/diagnostics.hpp"

namespace artiplan::pddl {

/// Parses and checks a domain. Returns nothing when there were errors (all of them are in `diagnostics`);
/// warnings (sloppy but unambiguous input) are added to `diagnostics` too.
std::optional<Domain> parse_domain(std::string_view text, std::string_view file_name, Diagnostics& diagnostics);

/// Parses a problem and checks it against its domain (objects, predicates, arities, types, domain name).
std::optional<Problem> parse_problem(std::string_view text, std::string_view file_name, const Domain& domain,
                                     Diagnostics& diagnostics);

/// Reads a file and parses it; a file that cannot be read is reported as an error at "path".
std::optional<Domain> parse_domain_file(const std::string& path, Diagnostics& diagnostics);
std::optional<Problem> parse_problem_file(const std::string& path, const Domain& domain, Diagnostics& diagnostics);

/// Convenience for programs: like the above, but throws PddlError (carrying every diagnostic) on error.
Domain load_domain(const std::string& path);
Problem load_problem(const std::string& path, const Domain& domain);
Domain load_domain_string(std::string_view text, std::string_view file_name = "<domain>");
Problem load_problem_string(std::string_view text, const Domain& domain, std::string_view file_name = "<problem>");

}  // namespace artiplan::pddl
