// plan-solve generate: options, output, reproducibility, errors and exit codes.

#include <gtest/gtest.h>

#include <filesystem>

#include "run_command.hpp"

namespace {

using artiplan::testing::run_plan_solve;
using artiplan::testing::slurp;

TEST(Generate, WritesAConditionalProblemToStandardOutput) {
  const auto r = run_plan_solve("generate --model conditional --joints 4 --granularity 90 --seed 3");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("(:domain articulated-conditional)"), std::string::npos);
  EXPECT_NE(r.out.find("(affected j4 l3 j3)"), std::string::npos);
  EXPECT_NE(r.out.find("; optimal plan length: "), std::string::npos);
  EXPECT_NE(r.out.find("--seed 3 --init straight --distribution normal"), std::string::npos);
}

TEST(Generate, SameSeedSameFileAndOutputOption) {
  const auto dir = std::filesystem::temp_directory_path() / ("artiplan-generate-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "p.pddl").string();
  const std::string args =
      "generate --model basic --joints 30 --granularity 30 --seed 99 --init random --distribution uniform";
  const auto written = run_plan_solve(args + " -o '" + file + "'");
  ASSERT_EQ(written.exit_code, 0) << written.err;
  EXPECT_TRUE(written.out.empty());
  const auto printed = run_plan_solve(args);
  EXPECT_EQ(slurp(file), printed.out);
  EXPECT_NE(printed.out.find("(:domain articulated-basic)"), std::string::npos);
  EXPECT_NE(run_plan_solve("generate --model basic --joints 30 --granularity 30 --seed 98 --init random").out,
            printed.out);
  std::filesystem::remove_all(dir);
}

TEST(Generate, BadOptionsAreBadInput) {
  auto r = run_plan_solve("generate --model basic --joints 3 --granularity 7 --seed 1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("granularity must be a divisor of 360"), std::string::npos);
  r = run_plan_solve("generate --model conditional --joints 1001 --granularity 90 --seed 1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--joints must be between 1 and 1000"), std::string::npos);
  EXPECT_EQ(run_plan_solve("generate --model relative --joints 3 --granularity 90 --seed 1").exit_code, 2);
  EXPECT_EQ(run_plan_solve("generate --model basic --granularity 90 --seed 1").exit_code, 2);
  EXPECT_EQ(run_plan_solve("generate --model basic --joints 3 --granularity 90 --seed 1 --init bent").exit_code, 2);
  r = run_plan_solve("generate --model basic --joints 3 --granularity 90 --seed 1 -o /nonexistent-dir/p.pddl");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cannot write /nonexistent-dir/p.pddl"), std::string::npos);
}

}  // namespace
