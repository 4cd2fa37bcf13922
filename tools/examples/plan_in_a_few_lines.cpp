// The library API in a few lines. With two arguments it plans for DOMAIN PROBLEM files; without, for a small
// two-link object in the basic model of Capitanelli et al. given as strings.
// Usage: plan_in_a_few_lines [DOMAIN PROBLEM]

#include <artiplan/planner.hpp>
#include <iostream>
#include <vector>

namespace {
constexpr const char* domain_text = R"(
(define (domain articulated-basic)
  (:requirements :strips :typing :equality :negative-preconditions)
  (:types link joint angle)
  (:predicates (connected ?joint - joint ?link - link) (angle-joint ?angle - angle ?joint - joint)
               (angle-before ?a1 ?a2 - angle))
  (:action increase-angle
    :parameters (?link1 ?link2 - link ?joint - joint ?a1 ?a2 - angle)
    :precondition (and (connected ?joint ?link1) (connected ?joint ?link2) (not (= ?link1 ?link2))
                       (angle-joint ?a1 ?joint) (angle-before ?a1 ?a2))
    :effect (and (not (angle-joint ?a1 ?joint)) (angle-joint ?a2 ?joint))))
)";
constexpr const char* problem_text = R"(
(define (problem two-links)
  (:domain articulated-basic)
  (:objects l0 l1 l2 - link j1 j2 - joint d0 d90 d180 d270 - angle)
  (:init (connected j1 l0) (connected j1 l1) (connected j2 l1) (connected j2 l2)
         (angle-before d0 d90) (angle-before d90 d180) (angle-before d180 d270) (angle-before d270 d0)
         (angle-joint d0 j1) (angle-joint d0 j2))
  (:goal (and (angle-joint d180 j1) (angle-joint d90 j2))))
)";
}  // namespace

int main(int argc, char** argv) {
  const artiplan::Budget budget{.time_seconds = 10};  // parsing, grounding and search together
  artiplan::Planner planner = argc > 2 ? artiplan::Planner::from_files(argv[1], argv[2], budget)
                                       : artiplan::Planner::from_strings(domain_text, problem_text, budget);
  const artiplan::Outcome outcome = planner.solve();  // engine "auto"
  if (!outcome.solved()) {  // bad PDDL, unsolvable, a limit, ...: the code says which (and is the exit code)
    std::cerr << artiplan::to_string(outcome.code) << ": " << outcome.message << "\n";
    return artiplan::exit_code(outcome.code);
  }
  std::cout << outcome.to_ipc();
  std::cerr << outcome.plan.size() << " steps by " << outcome.engine << ", " << outcome.statistics.expanded
            << " states expanded, " << outcome.timings.total_seconds << " s\n";

  // Replanning from another state reuses the grounded task: here, the same two links from where the plan ends.
  std::vector<artiplan::pddl::Atom> later = planner.problem().init;
  for (artiplan::pddl::Atom& atom : later)
    if (atom.predicate == "angle-joint") atom.arguments[0].name = "d90";
  const artiplan::Outcome again = planner.solve_from(later);
  std::cerr << "replanned: " << again.plan.size() << " steps" << (again.reground ? " (grounded again)" : "")
            << ", valid: " << planner.validate(again.plan).valid << "\n";
  return artiplan::exit_code(again.code);
}
