// The library API in a few lines. With two arguments it plans for DOMAIN PROBLEM files; without, for a small
// two-link object in the basic model of Capitanelli et al. given as strings.
// Usage: plan_in_a_few_lines [DOMAIN PROBLEM]

#include <artiplan/planner.hpp>
#include <iostream>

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

int main(int argc, char** argv) try {
  artiplan::search::SearchOptions options;  // engine "auto"
  options.limits.time_seconds = 10;
  const artiplan::Plan plan = argc > 2 ? artiplan::plan_files(argv[1], argv[2], options)
                                       : artiplan::plan_strings(domain_text, problem_text, options);
  if (!plan.solved()) {
    std::cerr << "no plan: " << artiplan::search::to_string(plan.status) << ": " << plan.message << "\n";
    return 1;
  }
  std::cout << plan.to_ipc();
  std::cerr << plan.steps.size() << " steps by " << plan.engine << ", " << plan.statistics.expanded
            << " states expanded, " << plan.statistics.total_seconds << " s\n";
  return 0;
} catch (const std::exception& e) {  // bad PDDL: pddl::PddlError carries every diagnostic
  std::cerr << e.what() << "\n";
  return 2;
}
