#include <gtest/gtest.h>

#include "artiplan/plan/plan_file.hpp"

namespace artiplan::plan {
namespace {

std::optional<Plan> parse(const std::string& text, pddl::Diagnostics& diagnostics) {
  return parse_plan(text, "plan.txt", diagnostics);
}

TEST(PlanFile, ReadsStepsCommentsPrefixesDurationsAndCase) {
  pddl::Diagnostics diagnostics;
  const std::optional<Plan> plan = parse(
      "; header comment\n"
      "\n"
      "0: (Pick-Up A) [1]\n"
      "  1:(stack a   b);trailing comment\n"
      "2.000 : (NOOP)\r\n"
      "(put-down\tb)\n"
      "; cost = 4 (unit cost)",
      diagnostics);
  ASSERT_TRUE(plan.has_value()) << diagnostics.format();
  ASSERT_EQ(plan->size(), 4U);
  EXPECT_EQ((*plan)[0], (PlanStep{"pick-up", {"a"}, {}}));
  EXPECT_EQ((*plan)[1], (PlanStep{"stack", {"a", "b"}, {}}));
  EXPECT_EQ((*plan)[2], (PlanStep{"noop", {}, {}}));
  EXPECT_EQ((*plan)[3], (PlanStep{"put-down", {"b"}, {}}));
  EXPECT_EQ((*plan)[0].location.line, 3U);
  EXPECT_EQ((*plan)[0].location.column, 4U);
  EXPECT_EQ((*plan)[1].location.line, 4U);
  EXPECT_EQ((*plan)[1].location.column, 5U);
  EXPECT_FALSE(diagnostics.has_errors());
}

TEST(PlanFile, EmptyTextIsTheEmptyPlan) {
  pddl::Diagnostics diagnostics;
  const std::optional<Plan> plan = parse("", diagnostics);
  ASSERT_TRUE(plan.has_value());
  EXPECT_TRUE(plan->empty());
}

TEST(PlanFile, WriteThenParseRoundTrips) {
  const Plan plan{{"unstack", {"c", "a"}, {}}, {"noop", {}, {}}, {"stack", {"b", "c"}, {}}};
  EXPECT_EQ(write_plan(plan), "(unstack c a)\n(noop)\n(stack b c)\n");
  pddl::Diagnostics diagnostics;
  EXPECT_EQ(parse(write_plan(plan), diagnostics), plan);
}

struct BadLine {
  std::string text;
  std::uint32_t line;
  std::uint32_t column;
  std::string message;
};

class PlanFileErrors : public ::testing::TestWithParam<BadLine> {};

TEST_P(PlanFileErrors, ReportLineColumnAndWhat) {
  pddl::Diagnostics diagnostics;
  EXPECT_FALSE(parse(GetParam().text, diagnostics).has_value());
  ASSERT_EQ(diagnostics.error_count(), 1U) << diagnostics.format();
  const pddl::Diagnostic& d = diagnostics.all().front();
  EXPECT_EQ(d.location.line, GetParam().line);
  EXPECT_EQ(d.location.column, GetParam().column);
  EXPECT_NE(d.message.find(GetParam().message), std::string::npos) << d.message;
  EXPECT_NE(d.format().find("plan.txt:" + std::to_string(GetParam().line) + ":" + std::to_string(GetParam().column)),
            std::string::npos)
      << d.format();
}

INSTANTIATE_TEST_SUITE_P(
    Syntax, PlanFileErrors,
    ::testing::Values(BadLine{"(a b)\n(c d\n", 2, 1, "missing ')'"}, BadLine{"pick-up a\n", 1, 1, "expected '('"},
                      BadLine{"(a)\n  ()\n", 2, 4, "empty action"}, BadLine{"3 (a b)\n", 1, 3, "expected ':'"},
                      BadLine{"(a b) (c d)\n", 1, 7, "unexpected text"}, BadLine{"(a (b))\n", 1, 4, "unexpected '('"},
                      BadLine{"(a b) [2\n", 1, 9, "missing ']'"}));

TEST(PlanFile, ReportsEveryBadLine) {
  pddl::Diagnostics diagnostics;
  EXPECT_FALSE(parse("x\n(ok)\ny\n", diagnostics).has_value());
  EXPECT_EQ(diagnostics.error_count(), 2U);
}

TEST(PlanFile, UnreadableFileIsAnErrorNamingIt) {
  pddl::Diagnostics diagnostics;
  EXPECT_FALSE(parse_plan_file("/nonexistent/dir/plan.txt", diagnostics).has_value());
  ASSERT_TRUE(diagnostics.has_errors());
  EXPECT_NE(diagnostics.format().find("/nonexistent/dir/plan.txt"), std::string::npos);
}

}  // namespace
}  // namespace artiplan::plan
