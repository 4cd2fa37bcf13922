// The quirks corpus (tests/data/pddl/quirks): published-PDDL habits, one directory each. Every file lists
// the diagnostics it must get ("; expect: warning 5:18 phrase"); the accepted cases marked "solvable" must
// also ground and solve, with the plan checked by the lifted validator.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "artiplan/pddl/parser.hpp"
#include "artiplan/plan/validator.hpp"
#include "artiplan/planner.hpp"

namespace artiplan::pddl {
namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = fs::path(ARTIPLAN_TEST_DATA_DIR) / "pddl" / "quirks";

struct Expectation {
  Severity severity = Severity::warning;
  std::uint32_t line = 0;
  std::uint32_t column = 0;
  std::string phrase;
};

struct FileExpectations {
  std::vector<Expectation> diagnostics;
  bool solvable = false;
};

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// "; expect: warning 5:18 phrase", "; expect: error 3:1 phrase", "; expect: solvable".
FileExpectations read_expectations(const fs::path& path) {
  FileExpectations out;
  std::istringstream lines(read_bytes(path));
  std::string line;
  const std::string marker = "; expect: ";
  while (std::getline(lines, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::size_t at = line.find(marker);
    if (at == std::string::npos) continue;
    std::istringstream fields(line.substr(at + marker.size()));
    std::string kind;
    fields >> kind;
    if (kind == "solvable") {
      out.solvable = true;
      continue;
    }
    Expectation expectation;
    expectation.severity = kind == "error" ? Severity::error : Severity::warning;
    EXPECT_TRUE(kind == "error" || kind == "warning") << path << ": bad expectation line: " << line;
    char colon = 0;
    fields >> expectation.line >> colon >> expectation.column;
    std::getline(fields >> std::ws, expectation.phrase);
    EXPECT_TRUE(colon == ':' && expectation.line > 0 && !expectation.phrase.empty())
        << path << ": bad expectation line: " << line;
    out.diagnostics.push_back(std::move(expectation));
  }
  return out;
}

// Every expectation matches one diagnostic (severity, line, column, phrase), and there is no other.
void expect_diagnostics(const fs::path& path, const Diagnostics& diagnostics, const FileExpectations& expected) {
  std::vector<const Diagnostic*> actual;
  for (const Diagnostic& diagnostic : diagnostics.all()) {
    if (diagnostic.severity != Severity::note) actual.push_back(&diagnostic);
  }
  for (const Expectation& e : expected.diagnostics) {
    const auto found = std::find_if(actual.begin(), actual.end(), [&](const Diagnostic* d) {
      return d->severity == e.severity && d->location.line == e.line && d->location.column == e.column &&
             d->message.find(e.phrase) != std::string::npos;
    });
    if (found == actual.end()) {
      ADD_FAILURE() << path.filename() << ": no " << (e.severity == Severity::error ? "error" : "warning") << " at "
                    << e.line << ":" << e.column << " containing \"" << e.phrase << "\"; got:\n"
                    << diagnostics.format();
    } else {
      actual.erase(found);
    }
  }
  for (const Diagnostic* unexpected : actual) ADD_FAILURE() << "unexpected diagnostic:\n" << unexpected->format();
}

bool any_error(const FileExpectations& expected) {
  return std::any_of(expected.diagnostics.begin(), expected.diagnostics.end(),
                     [](const Expectation& e) { return e.severity == Severity::error; });
}

std::vector<std::string> corpus_cases() {
  std::vector<std::string> names;
  for (const fs::directory_entry& entry : fs::directory_iterator(kCorpus)) {
    if (entry.is_directory()) names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

class QuirksCorpus : public ::testing::TestWithParam<std::string> {};

TEST_P(QuirksCorpus, BehavesAsItsCommentsSay) {
  const fs::path dir = kCorpus / GetParam();
  const fs::path domain_path = dir / "domain.pddl";
  const fs::path problem_path = dir / "problem.pddl";
  ASSERT_TRUE(fs::exists(domain_path)) << domain_path;

  const FileExpectations domain_expected = read_expectations(domain_path);
  Diagnostics domain_diagnostics;
  const std::optional<Domain> domain = parse_domain_file(domain_path.string(), domain_diagnostics);
  expect_diagnostics(domain_path, domain_diagnostics, domain_expected);
  if (any_error(domain_expected)) {
    EXPECT_FALSE(domain) << "refused cases must not give an AST";
    EXPECT_FALSE(fs::exists(problem_path)) << "a refused domain needs no problem";
    return;
  }
  ASSERT_TRUE(domain) << domain_diagnostics.format();
  ASSERT_TRUE(fs::exists(problem_path)) << "an accepted domain comes with a problem";

  const FileExpectations problem_expected = read_expectations(problem_path);
  Diagnostics problem_diagnostics;
  const std::optional<Problem> problem = parse_problem_file(problem_path.string(), *domain, problem_diagnostics);
  expect_diagnostics(problem_path, problem_diagnostics, problem_expected);
  if (any_error(problem_expected)) {
    EXPECT_FALSE(problem);
    EXPECT_FALSE(problem_expected.solvable);
    return;
  }
  ASSERT_TRUE(problem) << problem_diagnostics.format();
  if (!problem_expected.solvable) return;

  Planner planner = Planner::from_files(domain_path.string(), problem_path.string());
  const Outcome outcome = planner.solve();
  ASSERT_TRUE(outcome.solved()) << outcome.message;
  // The validator on the corpus's own parse of the files, independent of the planner's.
  const plan::ValidationResult validation = plan::validate(*domain, *problem, outcome.plan);
  EXPECT_TRUE(validation.valid) << validation.summary() << "\n" << outcome.to_ipc();
}

INSTANTIATE_TEST_SUITE_P(Cases, QuirksCorpus, ::testing::ValuesIn(corpus_cases()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

TEST(QuirksCorpus, HasRefusedAndSolvableCases) {
  std::size_t refused = 0, solvable = 0;
  for (const std::string& name : corpus_cases()) {
    const fs::path dir = kCorpus / name;
    if (any_error(read_expectations(dir / "domain.pddl"))) ++refused;
    if (fs::exists(dir / "problem.pddl")) {
      const FileExpectations problem = read_expectations(dir / "problem.pddl");
      refused += any_error(problem) ? 1 : 0;
      solvable += problem.solvable ? 1 : 0;
    }
  }
  EXPECT_GE(refused, 5u);
  EXPECT_GE(solvable, 10u);
}

}  // namespace
}  // namespace artiplan::pddl
