// plan-solve validate: exit codes and outputs.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "run_command.hpp"

namespace {

using artiplan::testing::run_plan_solve;

// Shell-quoted (appending avoids a false -Wrestrict of g++ 12 on chained string concatenation).
std::string quoted(const std::string& path) {
  std::string text = "'";
  text += path;
  text += '\'';
  return text;
}

std::string data(const std::string& name) { return quoted(std::string(ARTIPLAN_TEST_DATA_DIR) + "/plan/" + name); }

std::string blocks(const std::string& plan) {
  return "validate " + data("blocksworld-domain.pddl") + " " + data("blocksworld-problem.pddl") + " " + plan;
}

// A plan written to a temporary file for one test.
class TemporaryPlan {
 public:
  explicit TemporaryPlan(const std::string& text)
      : path_(std::filesystem::temp_directory_path() /
              ("artiplan-validate-" + std::to_string(::getpid()) + "-" + std::to_string(counter_++) + ".plan")) {
    std::ofstream(path_) << text;
  }
  ~TemporaryPlan() { std::filesystem::remove(path_); }
  TemporaryPlan(const TemporaryPlan&) = delete;
  TemporaryPlan& operator=(const TemporaryPlan&) = delete;
  [[nodiscard]] std::string arg() const { return quoted(path_.string()); }

 private:
  static inline int counter_ = 0;
  std::filesystem::path path_;
};

TEST(CliValidate, ValidPlanExitsZero) {
  const auto r = run_plan_solve(blocks(data("blocksworld-plan.txt")));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "valid: 6 steps, cost 6\n");
}

TEST(CliValidate, ActionCostsAreReported) {
  const auto r = run_plan_solve("validate " + data("costs-domain.pddl") + " " + data("costs-problem.pddl") + " " +
                                data("costs-plan.txt"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "valid: 3 steps, cost 8.5\n");
}

TEST(CliValidate, InvalidPlanExitsOneWithStepActionAndReason) {
  const TemporaryPlan plan("(unstack c a)\n(pick-up b)\n");
  const auto r = run_plan_solve(blocks(plan.arg()));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.out.find("invalid: step 2 (pick-up b): precondition (handempty) is false"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(":2:1"), std::string::npos) << r.out;
}

TEST(CliValidate, UnmetGoalExitsOne) {
  const TemporaryPlan plan("(unstack c a)\n");
  const auto r = run_plan_solve(blocks(plan.arg()));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("goal (on a b) is not satisfied"), std::string::npos) << r.out;
}

TEST(CliValidate, PlanSyntaxErrorExitsTwo) {
  const TemporaryPlan plan("(unstack c a)\n(put-down c\n");
  const auto r = run_plan_solve(blocks(plan.arg()));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(":2:1: error: missing ')'"), std::string::npos) << r.err;
}

TEST(CliValidate, UnreadableFileExitsTwo) {
  const auto r = run_plan_solve(blocks("/nonexistent/plan.txt"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/nonexistent/plan.txt"), std::string::npos) << r.err;
}

TEST(CliValidate, PddlErrorExitsTwo) {
  const TemporaryPlan broken("(define (domain broken) (:predicates (p)) (:action a :parameters () :effect (q)))");
  const auto r = run_plan_solve("validate " + broken.arg() + " " + data("blocksworld-problem.pddl") + " " +
                                data("blocksworld-plan.txt"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("error"), std::string::npos) << r.err;
}

TEST(CliValidate, MissingArgumentExitsTwo) {
  const auto r = run_plan_solve("validate " + data("blocksworld-domain.pddl"));
  EXPECT_EQ(r.exit_code, 2);
}

TEST(CliValidate, JsonDescribesTheFailure) {
  const TemporaryPlan plan("(unstack c a)\n(stack c z)\n");
  const auto r = run_plan_solve(blocks(plan.arg()) + " --json");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["valid"], false);
  EXPECT_EQ(j["length"], 2);
  EXPECT_EQ(j["failure"]["kind"], "unknown_object");
  EXPECT_EQ(j["failure"]["step"], 2);
  EXPECT_EQ(j["failure"]["action"], "(stack c z)");
}

TEST(CliValidate, JsonForAValidPlan) {
  const auto r = run_plan_solve(blocks(data("blocksworld-plan.txt")) + " --json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["valid"], true);
  EXPECT_EQ(j["cost"], 6.0);
  EXPECT_TRUE(j["failure"].is_null());
}

TEST(CliValidate, VerboseShowsWhatEachStepChanges) {
  const TemporaryPlan plan("(unstack c a)\n");
  const auto r = run_plan_solve(blocks(plan.arg()) + " --verbose");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("step 1 (unstack c a)\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  - (on c a)\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  + (holding c)\n"), std::string::npos) << r.out;
}

}  // namespace
