// plan-solve solve: the plan on standard output, and the exit code that tells a proof from an incomplete engine
// giving up.
#include <gtest/gtest.h>

#include <filesystem>

#include "run_command.hpp"

namespace {

using artiplan::testing::run_plan_solve;
namespace fs = std::filesystem;

const std::string kDomains = std::string(ARTIPLAN_SOURCE_DIR) + "/domains/articulated/";

TEST(SolveCommand, PrintsAPlanAndExitsZero) {
  const auto r =
      run_plan_solve("solve '" + kDomains + "conditional-domain.pddl' '" + kDomains + "conditional-3joints-90.pddl'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("(increase-angle"), std::string::npos) << r.out;
}

TEST(SolveCommand, AnIncompleteEngineGivingUpIsNotCalledUnsolvable) {
  const fs::path problem = fs::temp_directory_path() / ("artiplan-solve-cli-" + std::to_string(::getpid()) + ".pddl");
  ASSERT_EQ(
      run_plan_solve("generate --model conditional --joints 5 --granularity 90 --seed 1 -o '" + problem.string() + "'")
          .exit_code,
      0);
  const auto iw =
      run_plan_solve("solve '" + kDomains + "conditional-domain.pddl' '" + problem.string() + "' --engine iw");
  EXPECT_EQ(iw.exit_code, 10) << iw.out << iw.err;
  EXPECT_NE((iw.out + iw.err).find("not a proof"), std::string::npos) << iw.out << iw.err;
  // A complete engine solves the same problem.
  const auto bfs =
      run_plan_solve("solve '" + kDomains + "conditional-domain.pddl' '" + problem.string() + "' --engine bfs");
  EXPECT_EQ(bfs.exit_code, 0) << bfs.err;
  fs::remove(problem);
}

}  // namespace
