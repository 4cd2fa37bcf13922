// An outside program using the installed artiplan: parse, ground and solve a tiny task given as strings.
#include <artiplan/pddl/parser.hpp>
#include <artiplan/search/search.hpp>
#include <artiplan/task/grounder.hpp>
#include <iostream>

int main() {
  const auto domain = artiplan::pddl::load_domain_string(
      "(define (domain switch) (:predicates (on)) (:action flip :parameters () :precondition (not (on)) "
      ":effect (on)))");
  const auto problem =
      artiplan::pddl::load_problem_string("(define (problem p) (:domain switch) (:init) (:goal (on)))", domain);
  const artiplan::task::Task task = artiplan::task::ground(domain, problem);
  const auto result = artiplan::search::solve(task, {});
  if (result.status != artiplan::search::Status::solved || result.plan.size() != 1) return 1;
  std::cout << task.operator_label(result.plan[0]) << "\n";
  return 0;
}
