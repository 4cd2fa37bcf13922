// Every engine on the bundled articulated domains and on small hand-built tasks: plans pass the lifted
// validator, optimal engines reach the known optimum, outcomes are deterministic.

#include <gtest/gtest.h>

#include "articulated_problems.hpp"
#include "search_test_support.hpp"

namespace artiplan::search {
namespace {

using testing::LoadedTask;

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Case {
  std::string name;
  LoadedTask loaded;
  int optimal_length;
};

std::vector<Case> articulated_cases() {
  const std::string basic = read_text(testing::source_path("domains/articulated/basic-domain.pddl"));
  const std::string conditional = read_text(testing::source_path("domains/articulated/conditional-domain.pddl"));
  std::vector<Case> cases;
  cases.push_back({"basic-3joints-90",
                   testing::load_task(testing::source_path("domains/articulated/basic-domain.pddl"),
                                      testing::source_path("domains/articulated/basic-3joints-90.pddl")),
                   2});
  cases.push_back({"conditional-3joints-90",
                   testing::load_task(testing::source_path("domains/articulated/conditional-domain.pddl"),
                                      testing::source_path("domains/articulated/conditional-3joints-90.pddl")),
                   2});
  const auto b = testing::random_articulated_problem(false, 4, 60, 3);
  cases.push_back({"basic-4joints-60", testing::load_task_strings(basic, b.text), b.optimal_length});
  const auto c = testing::random_articulated_problem(true, 4, 60, 5);
  cases.push_back({"conditional-4joints-60", testing::load_task_strings(conditional, c.text), c.optimal_length});
  const auto d = testing::random_articulated_problem(true, 5, 90, 11);
  cases.push_back({"conditional-5joints-90", testing::load_task_strings(conditional, d.text), d.optimal_length});
  return cases;
}

TEST(Engines, EveryEngineSolvesTheArticulatedModels) {
  const std::vector<Case> cases = articulated_cases();
  for (const EngineInfo& engine : engines()) {
    for (const Case& c : cases) {
      SCOPED_TRACE(engine.name + " on " + c.name);
      SearchOptions options;
      options.engine = engine.name;
      options.limits.time_seconds = 20;
      const SearchResult result = solve(c.loaded.task, options);
      const bool incomplete = engine.name == "iw" || engine.name == "siw";
      if (incomplete && c.name.find("3joints") == std::string::npos && result.status == Status::not_found) {
        // IW(k) and SIW(k) prune states: beyond their width they may find nothing, and must say so honestly.
        EXPECT_NE(result.message.find("not a proof"), std::string::npos) << result.message;
        continue;
      }
      ASSERT_EQ(result.status, Status::solved) << result.message;
      const plan::ValidationResult verdict = testing::validate_plan(c.loaded, result.plan);
      EXPECT_TRUE(verdict.valid) << verdict.summary();
      EXPECT_EQ(result.cost, static_cast<std::int64_t>(result.plan.size()));
      if (engine.optimal) {
        EXPECT_EQ(static_cast<int>(result.plan.size()), c.optimal_length);
      }
      EXPECT_GE(static_cast<int>(result.plan.size()), c.optimal_length);
    }
  }
}

TEST(Engines, WholeTaskWithoutDecompositionToo) {
  for (const Case& c : articulated_cases()) {
    for (const char* name : {"bfs", "astar", "auto"}) {
      SCOPED_TRACE(std::string(name) + " on " + c.name);
      SearchOptions options;
      options.engine = name;
      options.decompose = false;
      const SearchResult result = solve(c.loaded.task, options);
      ASSERT_EQ(result.status, Status::solved) << result.message;
      EXPECT_TRUE(testing::validate_plan(c.loaded, result.plan).valid);
      if (std::string(name) != "auto") {
        EXPECT_EQ(static_cast<int>(result.plan.size()), c.optimal_length);
      }
    }
  }
}

// A task with action costs: a two-step cheap path and a one-step expensive one.
task::Task costly_shortcut() {
  task::TaskBuilder b;
  const task::FactId start = b.add_fact("start"), middle = b.add_fact("middle"), goal = b.add_fact("goal");
  b.add_variable("where", {start, middle, goal}, false);
  b.begin_operator("shortcut", {}, 10);
  b.add_precondition({start, true});
  b.add_effect(goal, true);
  b.add_effect(start, false);
  b.begin_operator("step1", {}, 2);
  b.add_precondition({start, true});
  b.add_effect(middle, true);
  b.add_effect(start, false);
  b.begin_operator("step2", {}, 3);
  b.add_precondition({middle, true});
  b.add_effect(goal, true);
  b.add_effect(middle, false);
  b.set_initial({start});
  b.set_goal({{goal, true}});
  b.set_action_costs(true);
  return b.finish();
}

TEST(Engines, AStarIsCostOptimalAndBfsLengthOptimal) {
  const task::Task t = costly_shortcut();
  SearchOptions options;
  for (const char* h : {"lmcut", "max"}) {
    options.engine = "astar";
    options.engine_options = {{"heuristic", h}};
    const SearchResult result = solve(t, options);
    ASSERT_EQ(result.status, Status::solved);
    EXPECT_EQ(result.cost, 5) << h;
    EXPECT_EQ(result.plan.size(), 2U);
  }
  options.engine = "bfs";
  options.engine_options.clear();
  const SearchResult shortest = solve(t, options);
  ASSERT_EQ(shortest.status, Status::solved);
  EXPECT_EQ(shortest.plan.size(), 1U);
  EXPECT_EQ(shortest.cost, 10);
}

TEST(Engines, AnytimeReportsBetterPlansUntilOptimal) {
  struct Recorder : Observer {
    std::vector<std::int64_t> costs;
    void on_plan(const std::vector<task::OperatorId>& /*plan*/, std::int64_t cost) override { costs.push_back(cost); }
  } recorder;
  const task::Task t = costly_shortcut();
  SearchOptions options;
  options.engine = "bfs";  // finds the expensive shortcut first
  options.anytime = true;
  options.observer = &recorder;
  const SearchResult result = solve(t, options);
  ASSERT_EQ(result.status, Status::solved);
  EXPECT_EQ(result.cost, 5);
  EXPECT_EQ(recorder.costs, (std::vector<std::int64_t>{10, 5}));
}

task::Task unsolvable_task() {
  task::TaskBuilder b;
  std::vector<task::FactId> bits;
  for (int i = 0; i < 4; ++i) bits.push_back(b.add_fact("bit" + std::to_string(i)));
  const task::FactId never = b.add_fact("never");
  for (int i = 0; i < 4; ++i) {
    b.begin_operator("flip-on", {std::to_string(i)}, 1);
    b.add_precondition({bits[i], false});
    b.add_effect(bits[i], true);
    b.begin_operator("flip-off", {std::to_string(i)}, 1);
    b.add_precondition({bits[i], true});
    b.add_effect(bits[i], false);
  }
  b.set_initial({});
  b.set_goal({{bits[0], true}, {never, true}});
  return b.finish();
}

TEST(Engines, CompleteEnginesProveUnsolvability) {
  const task::Task t = unsolvable_task();
  for (const char* name : {"bfs", "astar", "gbfs", "lazy-gbfs", "bfws", "agenda", "auto"}) {
    SearchOptions options;
    options.engine = name;
    options.decompose = false;
    const SearchResult result = solve(t, options);
    EXPECT_EQ(result.status, Status::unsolvable) << name << ": " << result.message;
  }
}

// Solvable in the delete relaxation, unsolvable in fact: one token, and two goals that each use it up; two free
// bits multiply the states. The greedy engines must exhaust them, the type-based open list included.
task::Task one_token_two_uses() {
  task::TaskBuilder b;
  const task::FactId token = b.add_fact("token");
  const task::FactId first = b.add_fact("first");
  const task::FactId second = b.add_fact("second");
  for (const auto& [name, goal] : {std::pair{"use-first", first}, std::pair{"use-second", second}}) {
    b.begin_operator(name, {}, 1);
    b.add_precondition({token, true});
    b.add_effect(goal, true);
    b.add_effect(token, false);
  }
  for (int i = 0; i < 2; ++i) {
    const task::FactId bit = b.add_fact("bit" + std::to_string(i));
    b.begin_operator("flip", {std::to_string(i)}, 1);
    b.add_precondition({bit, false});
    b.add_effect(bit, true);
  }
  b.set_initial({token});
  b.set_goal({{first, true}, {second, true}});
  return b.finish();
}

TEST(Engines, TypeBasedExplorationStaysComplete) {
  const task::Task t = one_token_two_uses();
  for (const char* name : {"lama", "gbfs", "lazy-gbfs"}) {
    for (const bool type_based : {false, true}) {
      SearchOptions options;
      options.engine = name;
      options.decompose = false;
      options.engine_options = {{"type-based", type_based}};
      const SearchResult result = solve(t, options);
      EXPECT_EQ(result.status, Status::unsolvable) << name << " type-based " << type_based << ": " << result.message;
      EXPECT_GE(result.statistics.expanded, 4U) << name << ": every state is expanded";
    }
  }
}

TEST(Engines, SameInputSamePlan) {
  const std::vector<Case> cases = articulated_cases();
  for (const EngineInfo& engine : engines()) {
    SearchOptions options;
    options.engine = engine.name;
    options.decompose = false;
    const SearchResult first = solve(cases.back().loaded.task, options);
    const SearchResult second = solve(cases.back().loaded.task, options);
    EXPECT_EQ(first.plan, second.plan) << engine.name;
    EXPECT_EQ(first.statistics.expanded, second.statistics.expanded) << engine.name;
  }
}

TEST(Engines, UnknownEngineOrOptionIsRefusedWithReasons) {
  const task::Task t = costly_shortcut();
  SearchOptions options;
  options.engine = "dijkstra";
  SearchResult r = solve(t, options);
  EXPECT_EQ(r.status, Status::unsupported);
  EXPECT_NE(r.message.find("unknown engine 'dijkstra'"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("astar"), std::string::npos) << r.message;
  options.engine = "iw";
  options.engine_options = {{"width", 5}};
  r = solve(t, options);
  EXPECT_EQ(r.status, Status::unsupported);
  EXPECT_NE(r.message.find("option 'width' of engine 'iw' must be between 1 and 2 (got 5)"), std::string::npos)
      << r.message;
  options.engine = "gbfs";
  options.engine_options = {{"heuristic", "magic"}};
  r = solve(t, options);
  EXPECT_EQ(r.status, Status::unsupported);
  EXPECT_NE(r.message.find("option 'heuristic' of engine 'gbfs' takes one of ff,"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("(got 'magic')"), std::string::npos) << r.message;
}

// What every engine declares holds: optimal engines are optimal (by cost if they declare action costs, else by
// length), complete engines prove unsolvability, and an incomplete one's "no plan" is never called a proof.
TEST(Engines, DeclaredSupportIsHonoured) {
  const task::Task costly = costly_shortcut();
  const task::Task unsolvable = unsolvable_task();
  for (const EngineInfo& engine : engines()) {
    SCOPED_TRACE(engine.name);
    SearchOptions options;
    options.engine = engine.name;
    options.decompose = false;
    const SearchResult cheap = solve(costly, options);
    ASSERT_EQ(cheap.status, Status::solved) << cheap.message;
    if (engine.optimal && engine.action_costs) {
      EXPECT_EQ(cheap.cost, 5);
    }
    if (engine.optimal && !engine.action_costs) {
      EXPECT_EQ(cheap.plan.size(), 1U);
    }
    const SearchResult none = solve(unsolvable, options);
    if (engine.complete) {
      EXPECT_EQ(none.status, Status::unsolvable) << none.message;
    } else {
      EXPECT_TRUE(none.status == Status::not_found || none.status == Status::unsolvable) << to_string(none.status);
    }
  }
}

}  // namespace
}  // namespace artiplan::search
