#pragma once
// Writing the AST back as PDDL text: parse(write(x)) == x.

#include <string>

#include "artiplan/pddl/ast.hpp"

namespace artiplan::pddl {

std::string write_domain(const Domain& domain);
std::string write_problem(const Problem& problem);
std::string write_condition(const Condition& condition);
std::string write_effect(const Effect& effect);
std::string write_atom(const Atom& atom);

}  // namespace artiplan::pddl
