// The planner object: one outcome for every way a call ends, one budget, replanning on the grounded task.

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <thread>

#include "artiplan/planner.hpp"
#include "search/articulated_problems.hpp"
#include "search/search_test_support.hpp"

namespace artiplan {
namespace {

std::string bundled(const std::string& relative) {
  return testing::source_path("domains/articulated/" + relative);
}
std::string conditional_domain() {
  return testing::slurp_for_test(bundled("conditional-domain.pddl"));
}

std::string angle_name(int steps, int granularity) {
  const int count = 360 / granularity;
  return "d" + std::to_string(((steps % count) + count) % count * granularity);
}

TEST(Planner, SolvesFilesAndTheValidatorAgrees) {
  Planner planner = Planner::from_files(bundled("conditional-domain.pddl"), bundled("conditional-3joints-90.pddl"));
  ASSERT_TRUE(planner.loaded().ok()) << planner.loaded().message;
  const Outcome outcome = planner.solve();
  ASSERT_TRUE(outcome.solved()) << outcome.message;
  EXPECT_EQ(outcome.plan.size(), 2U);
  EXPECT_EQ(outcome.operators.size(), outcome.plan.size());
  EXPECT_EQ(outcome.plan[0].action.substr(0, 6), "increa");
  EXPECT_NE(outcome.to_ipc().find("; cost = 2 (unit cost)"), std::string::npos);
  EXPECT_GE(outcome.timings.total_seconds, outcome.timings.search_seconds);
  EXPECT_GT(outcome.timings.parse_seconds, 0);
  EXPECT_TRUE(planner.validate(outcome.plan).valid);
  EXPECT_FALSE(outcome.reground);
}

TEST(Planner, BadInputIsAnOutcomeNotAnException) {
  Planner planner = Planner::from_strings("(define (domain broken", "", {}, "broken.pddl");
  EXPECT_EQ(planner.loaded().code, Code::bad_input);
  EXPECT_NE(planner.loaded().message.find("broken.pddl:1:"), std::string::npos) << planner.loaded().message;
  const Outcome outcome = planner.solve();
  EXPECT_EQ(outcome.code, Code::bad_input);
  EXPECT_FALSE(planner.grounded());
  Planner missing = Planner::from_files("/nonexistent/domain.pddl", "/nonexistent/problem.pddl");
  EXPECT_EQ(missing.loaded().code, Code::bad_input);
  EXPECT_EQ(exit_code(missing.solve().code), 2);
}

TEST(Planner, EngineOptionsAreCheckedBeforeGrounding) {
  Planner planner = Planner::from_files(bundled("conditional-domain.pddl"), bundled("conditional-3joints-90.pddl"));
  search::SearchOptions options;
  options.engine = "bfs";
  options.engine_options = {{"width", 2}};
  Outcome outcome = planner.solve(options);
  EXPECT_EQ(outcome.code, Code::bad_input);
  EXPECT_NE(outcome.message.find("engine 'bfs' has no option 'width'"), std::string::npos) << outcome.message;
  EXPECT_FALSE(planner.grounded());
  options.engine = "siw";
  options.engine_options = {{"width", 7}};
  EXPECT_EQ(planner.solve_from(std::vector<pddl::Atom>{}, options).code, Code::bad_input);
  options.engine = "warp";
  options.engine_options.clear();
  EXPECT_EQ(planner.solve(options).code, Code::bad_input);
  EXPECT_FALSE(planner.grounded());
  // The values reach the engine: SIW(1) cannot serialise these goals, SIW(2) can.
  options.engine = "siw";
  options.engine_options = {{"width", 1}};
  EXPECT_EQ(planner.solve(options).code, Code::not_found);
  options.engine_options = {{"width", 2}};
  outcome = planner.solve(options);
  ASSERT_TRUE(outcome.solved()) << outcome.message;
  EXPECT_TRUE(planner.validate(outcome.plan).valid);
}

TEST(Planner, BudgetCountsParsingAndGrounding) {
  std::vector<int> initial(50, 0), goal(50);
  for (std::size_t i = 0; i < goal.size(); ++i) goal[i] = static_cast<int>((i * 7 + i / 3) % 4);
  const auto problem = testing::articulated_problem(true, initial, goal, 90);
  Planner planner = Planner::from_strings(conditional_domain(), problem.text, Budget{.time_seconds = 1e-9});
  const Outcome outcome = planner.solve();
  EXPECT_EQ(outcome.code, Code::time_limit) << outcome.message;
  EXPECT_NE(outcome.message.find("grounding"), std::string::npos) << outcome.message;
  EXPECT_TRUE(outcome.plan.empty());
}

TEST(Planner, TwoPlannersInParallelThreads) {
  const std::string domain = conditional_domain();
  const auto a = testing::random_articulated_problem(true, 6, 60, 21);
  const auto b = testing::random_articulated_problem(true, 7, 90, 22);
  auto plan = [&domain](const std::string& problem) { return Planner::from_strings(domain, problem).solve(); };
  const Outcome alone_a = plan(a.text), alone_b = plan(b.text);
  ASSERT_TRUE(alone_a.solved());
  ASSERT_TRUE(alone_b.solved());
  Outcome together_a, together_b;
  std::thread first([&] { together_a = plan(a.text); });
  std::thread second([&] { together_b = plan(b.text); });
  first.join();
  second.join();
  EXPECT_EQ(together_a.to_ipc(), alone_a.to_ipc());
  EXPECT_EQ(together_b.to_ipc(), alone_b.to_ipc());
}

// Replans a 12-joint object from several new configurations through the facts of the grounded task, and checks
// every plan with the validator against the problem as it now stands and against a planner made from scratch.
TEST(Planner, ReplansFromFactsWithoutGroundingAgain) {
  constexpr std::size_t joints = 12;
  constexpr int granularity = 30;
  const auto first = testing::random_articulated_problem(true, joints, granularity, 5);
  Planner planner = Planner::from_strings(conditional_domain(), first.text);
  ASSERT_TRUE(planner.solve().solved());
  const std::size_t operators = planner.task().num_operators();
  for (unsigned seed = 1; seed <= 4; ++seed) {
    std::vector<task::FactId> facts;
    for (std::size_t j = 1; j <= joints; ++j) {
      const int k = static_cast<int>((seed * 5 + j * j) % 12);
      const std::vector<std::string> args{angle_name(k, granularity), "j" + std::to_string(j)};
      const std::optional<task::FactId> fact = planner.fact("angle-joint", args);
      ASSERT_TRUE(fact.has_value()) << args[0] << " " << args[1];
      facts.push_back(*fact);
    }
    const Outcome outcome = planner.solve_from(facts);
    ASSERT_TRUE(outcome.solved()) << outcome.message;
    EXPECT_FALSE(outcome.reground);
    EXPECT_EQ(outcome.timings.ground_seconds, 0);
    EXPECT_EQ(planner.task().num_operators(), operators);
    EXPECT_TRUE(planner.validate(outcome.plan).valid) << planner.validate(outcome.plan).summary();

    // The same problem written out and planned from scratch is solvable, and its validator agrees on our plan.
    Planner fresh = Planner::from_ast(planner.domain(), planner.problem());
    const Outcome again = fresh.solve();
    ASSERT_TRUE(again.solved());
    EXPECT_TRUE(fresh.validate(outcome.plan).valid);
  }
}

TEST(Planner, ReplansFromAtomsAndGroundsAgainOnlyWhenItMust) {
  const auto problem = testing::random_articulated_problem(true, 6, 90, 3);
  Planner planner = Planner::from_strings(conditional_domain(), problem.text);
  ASSERT_TRUE(planner.solve().solved());

  // Only fluent atoms change: the grounded task is reused.
  std::vector<pddl::Atom> init = planner.problem().init;
  for (pddl::Atom& atom : init)
    if (atom.predicate == "angle-joint") atom.arguments[0].name = "d180";
  Outcome outcome = planner.solve_from(init);
  ASSERT_TRUE(outcome.solved()) << outcome.message;
  EXPECT_FALSE(outcome.reground);
  EXPECT_TRUE(planner.validate(outcome.plan).valid);

  // A static atom goes (joint 6 no longer connects its links): the task is grounded again, and no plan exists
  // unless the goal needs nothing from joint 6.
  std::vector<pddl::Atom> broken;
  for (const pddl::Atom& atom : init)
    if (!(atom.predicate == "connected" && atom.arguments[0].name == "j6")) broken.push_back(atom);
  outcome = planner.solve_from(broken);
  EXPECT_TRUE(outcome.reground);
  if (outcome.solved()) {
    EXPECT_TRUE(planner.validate(outcome.plan).valid);
  }
}

TEST(Planner, RefusesAStateThatIsNoneOfTheTasks) {
  const auto problem = testing::random_articulated_problem(true, 3, 90, 1);
  Planner planner = Planner::from_strings(conditional_domain(), problem.text);
  ASSERT_TRUE(planner.ground().ok());
  const std::vector<std::string> a{"d0", "j1"}, b{"d90", "j1"};
  const std::vector<task::FactId> two_angles{*planner.fact("angle-joint", a), *planner.fact("angle-joint", b)};
  const Outcome outcome = planner.solve_from(two_angles);
  EXPECT_EQ(outcome.code, Code::bad_input);
  EXPECT_NE(outcome.message.find("both hold"), std::string::npos) << outcome.message;
  const std::vector<task::FactId> out_of_range{static_cast<task::FactId>(planner.task().num_facts() + 7)};
  EXPECT_EQ(planner.solve_from(out_of_range).code, Code::bad_input);
}

TEST(Planner, FactsAreTypedAtoms) {
  const auto problem = testing::random_articulated_problem(false, 3, 90, 1);
  Planner planner = Planner::from_strings(testing::slurp_for_test(bundled("basic-domain.pddl")), problem.text);
  ASSERT_TRUE(planner.ground().ok());
  const task::Task& task = planner.task();
  std::size_t angle_facts = 0;
  for (task::FactId f = 0; f < task.num_facts(); ++f) {
    const task::AtomView atom = task.atom(f);
    if (atom.predicate != "angle-joint") continue;
    ++angle_facts;
    ASSERT_EQ(atom.arguments.size(), 2U);
    EXPECT_EQ(planner.fact(atom.predicate, atom.arguments), f);
  }
  EXPECT_EQ(angle_facts, 3U * 4U);
}

TEST(Planner, ExampleProgramRuns) {
  const std::string binary = std::string(ARTIPLAN_BINARY_DIR) + "/tools/plan_in_a_few_lines";
  ASSERT_TRUE(std::ifstream(binary).good()) << "build the example first: " << binary;
  const std::string out = std::string(ARTIPLAN_BINARY_DIR) + "/tests/example-output.txt";
  const int status = std::system(("'" + binary + "' >'" + out + "' 2>/dev/null").c_str());
  ASSERT_EQ(status, 0);
  const std::string text = testing::slurp_for_test(out);
  EXPECT_NE(text.find("(increase-angle"), std::string::npos) << text;
  EXPECT_NE(text.find("; cost = 3 (unit cost)"), std::string::npos) << text;
}

}  // namespace
}  // namespace artiplan
