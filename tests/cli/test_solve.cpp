// plan-solve solve: the plan on standard output, and the exit code that tells a proof from an incomplete engine
// giving up.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "run_command.hpp"

namespace {

using artiplan::testing::run_plan_solve;
namespace fs = std::filesystem;

using artiplan::testing::kArticulatedDomains;

TEST(SolveCommand, PrintsAPlanAndExitsZero) {
  const auto r = run_plan_solve("solve '" + kArticulatedDomains + "conditional-domain.pddl' '" + kArticulatedDomains +
                                "conditional-3joints-90.pddl'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("(increase-angle"), std::string::npos) << r.out;
}

TEST(SolveCommand, JsonReportsThePlanTimesAndTheProcessMemory) {
  const auto r = run_plan_solve("solve '" + kArticulatedDomains + "conditional-domain.pddl' '" + kArticulatedDomains +
                                "conditional-3joints-90.pddl' --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json out = nlohmann::json::parse(r.out);
  EXPECT_EQ(out.at("status"), "solved");
  EXPECT_EQ(out.at("plan").size(), out.at("plan_length").get<std::size_t>());
  const nlohmann::json& statistics = out.at("statistics");
  for (const char* key : {"parse_seconds", "grounding_seconds", "search_seconds", "total_seconds", "peak_memory_bytes",
                          "peak_resident_bytes", "bytes_per_state", "bytes_per_node", "operators", "facts"})
    EXPECT_TRUE(statistics.contains(key)) << key;
  // The whole process's peak, parsing and grounding included: at least the megabyte a C++ process starts with.
  EXPECT_GT(statistics.at("process_peak_resident_bytes").get<std::size_t>(), std::size_t{1} << 20);
}

TEST(SolveCommand, AnIncompleteEngineGivingUpIsNotCalledUnsolvable) {
  const fs::path problem = fs::temp_directory_path() / ("artiplan-solve-cli-" + std::to_string(::getpid()) + ".pddl");
  ASSERT_EQ(
      run_plan_solve("generate --model conditional --joints 5 --granularity 90 --seed 1 -o '" + problem.string() + "'")
          .exit_code,
      0);
  const auto iw = run_plan_solve("solve '" + kArticulatedDomains + "conditional-domain.pddl' '" + problem.string() +
                                 "' --engine iw");
  EXPECT_EQ(iw.exit_code, 10) << iw.out << iw.err;
  EXPECT_NE((iw.out + iw.err).find("not a proof"), std::string::npos) << iw.out << iw.err;
  // A complete engine solves the same problem.
  const auto bfs = run_plan_solve("solve '" + kArticulatedDomains + "conditional-domain.pddl' '" + problem.string() +
                                  "' --engine bfs");
  EXPECT_EQ(bfs.exit_code, 0) << bfs.err;
  fs::remove(problem);
}

TEST(SolveCommand, WholeTaskSearchesATaskThatSplitsAsOne) {
  // The basic model splits into one part per joint; --whole-task plans for all of them at once.
  const std::string task =
      "'" + kArticulatedDomains + "basic-domain.pddl' '" + kArticulatedDomains + "basic-3joints-90.pddl'";
  const fs::path plan = fs::temp_directory_path() / ("artiplan-whole-task-" + std::to_string(::getpid()) + ".plan");
  const auto parts = run_plan_solve("solve " + task);
  ASSERT_EQ(parts.exit_code, 0) << parts.err;
  EXPECT_NE(parts.err.find("independent parts"), std::string::npos) << parts.err;
  const auto whole = run_plan_solve("solve " + task + " --whole-task --plan-file '" + plan.string() + "'");
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  EXPECT_EQ(whole.err.find("independent parts"), std::string::npos) << whole.err;
  EXPECT_EQ(run_plan_solve("validate " + task + " '" + plan.string() + "'").exit_code, 0);
  fs::remove(plan);
}

TEST(SolveCommand, BadPddlIsALocatedErrorWithExitTwo) {
  const fs::path dir = fs::temp_directory_path() / ("artiplan-solve-bad-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "domain.pddl") << "(define (domain d)\n  (:predicates (p))\n  (:action a :effect (q)))\n";
  std::ofstream(dir / "problem.pddl") << "(define (problem p) (:domain d) (:goal (p)))\n";
  const auto r =
      run_plan_solve("solve '" + (dir / "domain.pddl").string() + "' '" + (dir / "problem.pddl").string() + "' --json");
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("domain.pddl:3:"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("\"bad input\""), std::string::npos) << r.out;
  fs::remove_all(dir);
}

TEST(EnginesCommand, ListsEveryEngineWithItsCapabilities) {
  const auto text = run_plan_solve("engines");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  for (const char* engine : {"auto", "bfs", "astar", "iw"})
    EXPECT_NE(text.out.find(std::string(engine) + " "), std::string::npos) << engine << "\n" << text.out;
  const auto json = run_plan_solve("engines --json");
  ASSERT_EQ(json.exit_code, 0);
  EXPECT_NE(json.out.find("\"conditional_effects\""), std::string::npos) << json.out;
}

#ifdef ARTIPLAN_HAVE_PERCEPTION
// The robot-side commands live in plan-solve-robot; plan-solve hands them on with the same arguments.
TEST(RobotSideCommands, AreHandedOnToPlanSolveRobot) {
  const auto r = run_plan_solve("perceive --help");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("image"), std::string::npos) << r.out;
  const auto help = run_plan_solve("--help");
  EXPECT_NE(help.out.find("Robot-side commands"), std::string::npos) << help.out;
}
#endif

}  // namespace
