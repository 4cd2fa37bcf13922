#pragma once
// Small helpers shared by the PDDL tests: parse inline text, find a diagnostic.

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <string_view>

#include "artiplan/pddl/parser.hpp"

namespace artiplan::pddl::testing {

struct DomainResult {
  std::optional<Domain> domain;
  Diagnostics diagnostics;
};

inline DomainResult parse_domain_text(std::string_view text) {
  DomainResult result;
  result.domain = parse_domain(text, "domain.pddl", result.diagnostics);
  return result;
}

/// The first diagnostic of `severity` whose message contains `needle`, or null.
inline const Diagnostic* find_diagnostic(const Diagnostics& diagnostics, Severity severity, std::string_view needle) {
  for (const Diagnostic& diagnostic : diagnostics.all()) {
    if (diagnostic.severity == severity && diagnostic.message.find(needle) != std::string::npos) return &diagnostic;
  }
  return nullptr;
}

/// Expects an error containing `needle` at line:column.
inline void expect_error_at(const Diagnostics& diagnostics, std::string_view needle, std::uint32_t line,
                            std::uint32_t column) {
  const Diagnostic* found = find_diagnostic(diagnostics, Severity::error, needle);
  ASSERT_NE(found, nullptr) << "no error containing '" << needle << "' in:\n" << diagnostics.format();
  EXPECT_EQ(found->location.line, line) << found->format();
  EXPECT_EQ(found->location.column, column) << found->format();
}

inline void expect_warning(const Diagnostics& diagnostics, std::string_view needle) {
  EXPECT_NE(find_diagnostic(diagnostics, Severity::warning, needle), nullptr)
      << "no warning containing '" << needle << "' in:\n"
      << diagnostics.format();
}

/// A typed domain the problem tests share.
inline constexpr std::string_view kLogisticsDomain = R"(
(define (domain mini-logistics)
  (:requirements :strips :typing :action-costs)
  (:types truck package - locatable  location)
  (:constants depot - location)
  (:predicates (at ?x - locatable ?l - location) (in ?p - package ?t - truck) (road ?a ?b - location))
  (:functions (total-cost) - number (distance ?a ?b - location) - number)
  (:action drive
    :parameters (?t - truck ?from ?to - location)
    :precondition (and (at ?t ?from) (road ?from ?to))
    :effect (and (not (at ?t ?from)) (at ?t ?to) (increase (total-cost) (distance ?from ?to)))))
)";

}  // namespace artiplan::pddl::testing
