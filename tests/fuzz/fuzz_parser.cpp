// libFuzzer entry point: arbitrary bytes go to parse_domain and, against a fixed domain, to parse_problem.
// Any crash, sanitizer report, leak or uncaught exception is a bug; errors in the diagnostics are fine.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "artiplan/pddl/parser.hpp"
#include "artiplan/pddl/writer.hpp"

namespace {

const artiplan::pddl::Domain& fixed_domain() {
  static const artiplan::pddl::Domain domain = artiplan::pddl::load_domain_string(R"(
(define (domain fuzz)
  (:requirements :adl :derived-predicates :action-costs)
  (:types block room - object)
  (:constants table - room)
  (:predicates (on ?x ?y - block) (in ?b - block ?r - room) (clear ?x - block) (tall ?x - block))
  (:functions (total-cost) - number (weight ?b - block) - number)
  (:derived (tall ?x - block) (exists (?y - block) (on ?x ?y)))
  (:action move :parameters (?x ?y - block)
    :precondition (and (clear ?x) (not (= ?x ?y)))
    :effect (and (on ?x ?y) (forall (?z - block) (when (on ?x ?z) (not (on ?x ?z))))
                 (increase (total-cost) (weight ?x)))))
)");
  return domain;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  artiplan::pddl::Diagnostics diagnostics;
  const auto domain = artiplan::pddl::parse_domain(text, "fuzz-domain.pddl", diagnostics);
  if (domain) {
    // What parses must also write and parse back.
    artiplan::pddl::Diagnostics again;
    const auto reparsed = artiplan::pddl::parse_domain(artiplan::pddl::write_domain(*domain), "w", again);
    if (!reparsed || !(*reparsed == *domain)) __builtin_trap();
  }
  (void)artiplan::pddl::parse_problem(text, "fuzz-problem.pddl", fixed_domain(), diagnostics);
  (void)diagnostics.format();
  return 0;
}
