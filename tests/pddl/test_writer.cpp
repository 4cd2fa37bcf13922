// The writer: parse -> write -> parse gives an equal AST, on every bundled file and on tricky inputs.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>

#include "artiplan/pddl/writer.hpp"
#include "pddl_test_helpers.hpp"

namespace artiplan::pddl {
namespace {

namespace fs = std::filesystem;

Domain round_trip(const Domain& domain) {
  Diagnostics diagnostics;
  const std::string text = write_domain(domain);
  std::optional<Domain> again = parse_domain(text, "<written>", diagnostics);
  EXPECT_TRUE(again) << diagnostics.format() << text;
  return again ? *again : Domain{};
}

Problem round_trip(const Problem& problem, const Domain& domain) {
  Diagnostics diagnostics;
  const std::string text = write_problem(problem);
  std::optional<Problem> again = parse_problem(text, "<written>", domain, diagnostics);
  EXPECT_TRUE(again) << diagnostics.format() << text;
  return again ? *again : Problem{};
}

// Each directory under domains/ holds *domain*.pddl files and problems; with several domains, a problem
// belongs to the domain whose name before "domain" starts the problem's name (basic-domain -> basic-...).
std::map<fs::path, std::vector<fs::path>> bundled_files() {
  std::map<fs::path, std::vector<fs::path>> problems_by_domain;
  std::map<fs::path, std::vector<fs::path>> by_directory;
  for (const auto& entry : fs::recursive_directory_iterator(fs::path(ARTIPLAN_SOURCE_DIR) / "domains")) {
    if (entry.is_regular_file() && entry.path().extension() == ".pddl") {
      by_directory[entry.path().parent_path()].push_back(entry.path());
    }
  }
  for (auto& [directory, files] : by_directory) {
    std::sort(files.begin(), files.end());
    std::vector<fs::path> domains;
    for (const fs::path& file : files) {
      if (file.filename().string().find("domain") != std::string::npos) domains.push_back(file);
    }
    for (const fs::path& domain : domains) problems_by_domain[domain];
    for (const fs::path& file : files) {
      const std::string name = file.filename().string();
      if (name.find("domain") != std::string::npos) continue;
      for (const fs::path& domain : domains) {
        const std::string domain_name = domain.filename().string();
        const std::string prefix = domain_name.substr(0, domain_name.find("domain"));
        if (domains.size() == 1 || name.rfind(prefix, 0) == 0) {
          problems_by_domain[domain].push_back(file);
          break;
        }
      }
    }
  }
  return problems_by_domain;
}

TEST(PddlWriter, RoundTripsEveryBundledDomainAndProblem) {
  const auto files = bundled_files();
  ASSERT_GE(files.size(), 2u);  // at least the two articulated models
  std::size_t problems = 0;
  for (const auto& [domain_path, problem_paths] : files) {
    SCOPED_TRACE(domain_path.string());
    Diagnostics diagnostics;
    const std::optional<Domain> domain = parse_domain_file(domain_path.string(), diagnostics);
    ASSERT_TRUE(domain) << diagnostics.format();
    EXPECT_EQ(round_trip(*domain), *domain);
    EXPECT_FALSE(problem_paths.empty()) << "a bundled domain without problems";
    for (const fs::path& problem_path : problem_paths) {
      SCOPED_TRACE(problem_path.string());
      const std::optional<Problem> problem = parse_problem_file(problem_path.string(), *domain, diagnostics);
      ASSERT_TRUE(problem) << diagnostics.format();
      EXPECT_EQ(round_trip(*problem, *domain), *problem);
      ++problems;
    }
  }
  EXPECT_GE(problems, 2u);
}

TEST(PddlWriter, EqualityIgnoresLocationsButNotMeaning) {
  const Domain a = load_domain_string("(define (domain d) (:predicates (p ?x)))");
  const Domain b = load_domain_string("(define (domain d)\n\n   (:predicates\n (p ?x)))");
  const Domain c = load_domain_string("(define (domain d) (:predicates (p ?y)))");
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(PddlWriter, RoundTripsTrickyStructures) {
  // Untyped items before typed ones in separate sections, either-types, nested quantifiers, costs.
  const Domain domain = load_domain_string(R"(
(define (domain tricky)
  (:requirements :adl :derived-predicates :action-costs)
  (:types plain) (:types a b - plain c - (either a b))
  (:constants k1) (:constants k2 - a)
  (:predicates (p ?x) (q ?x - (either a b) ?y - c) (r) (d ?x))
  (:functions (total-cost) - number (w ?x - a) - number)
  (:derived (d ?x) (and (p ?x) (not (r))))
  (:derived (d ?x) (imply (r) (p ?x)))
  (:action act
    :parameters (?x ?y - a ?z)
    :precondition (and (or (p ?x) (and)) (forall (?u - c) (exists (?v - a) (q ?v ?u))) (not (= ?x k2)))
    :effect (and (when (and) (r)) (forall (?u) (when (not (p ?u)) (and (p ?u) (not (r)))))
                 (increase (total-cost) 0.25) (increase (total-cost) (w ?y)))))
)");
  EXPECT_EQ(round_trip(domain), domain);
  const Problem problem = load_problem_string(R"(
(define (problem tp) (:domain tricky) (:objects o1 o2) (:objects o3 - a o4 - c)
  (:init (p o1) (r) (= (total-cost) 0) (= (w o3) 1.5) (= (w k2) 1e3))
  (:goal (or (p o2) (forall (?x - a) (p ?x))))
  (:metric minimize (total-cost))))",
                                              domain);
  EXPECT_EQ(round_trip(problem, domain), problem);
}

TEST(PddlWriter, WritesFormulasCompactly) {
  const Domain domain = load_domain_string(
      "(define (domain d) (:requirements :adl) (:predicates (p ?x) (q)) (:action a :parameters (?x)"
      " :precondition (and (p ?x) (not (q))) :effect (forall (?y) (when (p ?y) (not (p ?y))))))");
  EXPECT_EQ(write_condition(domain.actions[0].precondition), "(and (p ?x) (not (q)))");
  EXPECT_EQ(write_effect(domain.actions[0].effect), "(forall (?y) (when (p ?y) (not (p ?y))))");
  EXPECT_EQ(write_atom(domain.actions[0].precondition.children[0].atom), "(p ?x)");
}

}  // namespace
}  // namespace artiplan::pddl
