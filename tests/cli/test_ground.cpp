// plan-solve ground: statistics on the bundled models, JSON output, exit codes for bad and unsupported input.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "run_command.hpp"

using artiplan::testing::run_plan_solve;

namespace {

std::string domains() { return std::string(ARTIPLAN_SOURCE_DIR) + "/domains/articulated/"; }
std::string data() { return std::string(ARTIPLAN_TEST_DATA_DIR) + "/task/"; }

TEST(GroundCommand, PrintsStatisticsOfTheConditionalModel) {
  const auto r = run_plan_solve("ground '" + domains() + "conditional-domain.pddl' '" + domains() +
                                "conditional-3joints-90.pddl'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("facts: 12"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("operators: 24"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("conditional effects: 96"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("variable domain sizes: 4x3"), std::string::npos) << r.out;
}

TEST(GroundCommand, JsonOutput) {
  const auto r =
      run_plan_solve("ground '" + domains() + "basic-domain.pddl' '" + domains() + "basic-3joints-90.pddl' --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["facts"], 12);
  EXPECT_EQ(j["variables"], 3);
  EXPECT_EQ(j["mutex_groups"], 3);
  EXPECT_EQ(j["operators"], 24);
  EXPECT_EQ(j["conditional_effects"], 0);
  EXPECT_EQ(j["variable_domain_sizes"]["4"], 3);
  EXPECT_TRUE(j["times"].contains("ground"));
}

TEST(GroundCommand, SyntaxErrorExitsTwoWithLocation) {
  const auto r = run_plan_solve("ground '" + data() + "unbalanced-domain.pddl' '" + data() + "simple-problem.pddl'");
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("unbalanced-domain.pddl:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("error:"), std::string::npos) << r.err;
}

TEST(GroundCommand, MissingFileExitsTwo) {
  const auto r = run_plan_solve("ground '" + data() + "no-such-domain.pddl' '" + data() + "simple-problem.pddl'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no-such-domain.pddl"), std::string::npos) << r.err;
}

TEST(GroundCommand, UnsupportedConstructExitsThree) {
  const auto r = run_plan_solve("ground '" + data() + "durative-domain.pddl' '" + data() + "simple-problem.pddl'");
  EXPECT_EQ(r.exit_code, 3) << r.out << r.err;
  EXPECT_NE(r.err.find("durative"), std::string::npos) << r.err;
}

}  // namespace
