// plan-solve solve's engine options come from the registry: one flag per declared option, --option NAME=VALUE
// for any of them, and exit 2 naming the engine and the option for a value the engine does not take.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "run_command.hpp"

namespace {

using artiplan::testing::run_plan_solve;
using artiplan::testing::slurp;

using artiplan::testing::kArticulatedDomains;
const std::string kProblem =
    "'" + kArticulatedDomains + "conditional-domain.pddl' '" + kArticulatedDomains + "conditional-3joints-90.pddl'";

nlohmann::json engines_json() {
  const auto r = run_plan_solve("engines --json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

TEST(EngineOptions, EveryDeclaredOptionIsAFlagOfSolveAndListed) {
  const nlohmann::json engines = engines_json();
  const auto help = run_plan_solve("solve --help");
  ASSERT_EQ(help.exit_code, 0) << help.err;
  const auto listing = run_plan_solve("engines");
  std::size_t options = 0;
  for (const auto& engine : engines) {
    const std::string name = engine.at("name");
    EXPECT_TRUE(engine.contains("complete")) << name;
    for (const auto& option : engine.at("options")) {
      const std::string flag = "--" + option.at("name").get<std::string>();
      EXPECT_NE(help.out.find(flag), std::string::npos) << flag << "\n" << help.out;
      EXPECT_NE(listing.out.find(flag), std::string::npos) << flag;
      EXPECT_FALSE(option.at("help").get<std::string>().empty());
      EXPECT_TRUE(option.contains("default") && option.contains("type"));
      if (option.at("type") == "integer") {
        EXPECT_TRUE(option.at("default").is_number_integer()) << flag;
        EXPECT_TRUE(!option.contains("maximum") || option.at("maximum").is_number_integer()) << flag;
      }
      ++options;
    }
  }
  EXPECT_GE(options, 8U);
  EXPECT_NE(help.out.find("--option"), std::string::npos);
  // The help of a generated flag says which engines take it.
  EXPECT_NE(help.out.find("engines: iw (default 2), siw (default 2)"), std::string::npos) << help.out;
}

TEST(EngineOptions, AnOptionTheEngineDoesNotTakeIsBadInput) {
  auto r = run_plan_solve("solve " + kProblem + " --engine bfs --width 2");
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("engine 'bfs' has no option 'width'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("engines that take it: iw, siw"), std::string::npos) << r.err;
  r = run_plan_solve("solve " + kProblem + " --heuristic ff --json");  // auto takes no heuristic
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.out.find("\"bad input\""), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("engine 'auto' has no option 'heuristic'"), std::string::npos) << r.err;
  r = run_plan_solve("solve " + kProblem + " --engine lama --option depth=3");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(
      r.err.find(
          "engine 'lama' has no option 'depth' (its options: preferred-operators, landmark-preferred, type-based)"),
      std::string::npos)
      << r.err;
}

TEST(EngineOptions, ValuesOutOfRangeOrOfTheWrongTypeAreBadInput) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--engine iw --width 3", "option 'width' of engine 'iw' must be between 1 and 2 (got 3)"},
      {"--engine wastar --weight 0.5", "option 'weight' of engine 'wastar' must be at least 1 (got 0.5)"},
      {"--engine siw --option width=wide", "option 'width' of engine 'siw' takes an integer (got 'wide')"},
      {"--engine gbfs --heuristic magic", "option 'heuristic' of engine 'gbfs' takes one of ff, add"},
      {"--engine gbfs --option preferred-operators=maybe", "takes true or false (got 'maybe')"},
      {"--engine astar --option weight", "--option takes NAME=VALUE (got 'weight')"},
      {"--engine astar --weight 2 --option weight=3", "option 'weight' given twice"},
      {"--engine dijkstra", "unknown engine 'dijkstra'; engines: auto, "},
  };
  for (const auto& [arguments, message] : cases) {
    const auto r = run_plan_solve("solve " + kProblem + " " + arguments);
    EXPECT_EQ(r.exit_code, 2) << arguments << "\n" << r.out << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << arguments << "\n" << r.err;
  }
}

TEST(EngineOptions, TheShortFlagsAndOptionSayTheSame) {
  const auto flag = run_plan_solve("solve " + kProblem + " --engine astar --heuristic max --weight 1 --quiet");
  ASSERT_EQ(flag.exit_code, 0) << flag.err;
  const auto generic =
      run_plan_solve("solve " + kProblem + " --engine astar --option heuristic=max --option weight=1 --quiet");
  ASSERT_EQ(generic.exit_code, 0) << generic.err;
  EXPECT_EQ(flag.out, generic.out);
  EXPECT_NE(flag.out.find("(increase-angle"), std::string::npos);
  const auto off =
      run_plan_solve("solve " + kProblem + " --engine lazy-gbfs --option preferred-operators=false --quiet");
  EXPECT_EQ(off.exit_code, 0) << off.err;
  // The value reaches the engine: SIW(1) gives up on this problem (exit 10), SIW(2) solves it.
  EXPECT_EQ(run_plan_solve("solve " + kProblem + " --engine siw --width 1 --quiet").exit_code, 10);
  EXPECT_EQ(run_plan_solve("solve " + kProblem + " --engine siw --option width=2 --quiet").exit_code, 0);
}

// docs/cli.md names every engine and every option (the registry is the source; this keeps the page in step).
TEST(EngineOptions, TheCliPageNamesEveryEngineAndOption) {
  const std::string page = slurp(std::string(ARTIPLAN_SOURCE_DIR) + "/docs/cli.md");
  for (const auto& engine : engines_json()) {
    const std::string name = engine.at("name");
    EXPECT_NE(page.find("| `" + name + "` |"), std::string::npos) << name;
    for (const auto& option : engine.at("options"))
      EXPECT_NE(page.find("`--" + option.at("name").get<std::string>()), std::string::npos) << option.at("name");
  }
}

}  // namespace
