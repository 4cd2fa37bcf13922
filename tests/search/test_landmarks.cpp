// Landmarks and orderings on a small hand-made task whose landmarks are known by hand, and the landmark-count
// bookkeeping (accepted landmarks along a path, landmarks required again).

#include <gtest/gtest.h>

#include <algorithm>

#include "artiplan/search/heuristic.hpp"
#include "search/compiled_task.hpp"
#include "search/landmarks/landmark_count.hpp"
#include "search/landmarks/landmark_graph.hpp"
#include "search/transition.hpp"
#include "search_test_support.hpp"

namespace artiplan::search {
namespace {

using landmarks::LandmarkGraph;
using landmarks::OrderingKind;

// A robot at A, B or C (one variable); the door between B and C opens with a key that lies at A.
//   move-a-b, move-b-a, move-b-c (needs the door open), pick-key (at A), open-door (at B, with the key).
struct DoorTask {
  task::Task task;
  task::FactId at_a, at_b, at_c, key, open;
};

DoorTask door_task(std::vector<task::Literal> goal, bool conditional_key = false) {
  task::TaskBuilder b;
  DoorTask d;
  d.at_a = b.add_fact("at-a");
  d.at_b = b.add_fact("at-b");
  d.at_c = b.add_fact("at-c");
  d.key = b.add_fact("have-key");
  d.open = b.add_fact("door-open");
  b.add_variable("at", {d.at_a, d.at_b, d.at_c}, false);
  auto move = [&](const char* name, task::FactId from, task::FactId to, std::vector<task::FactId> extra) {
    b.begin_operator(name, {}, 1);
    b.add_precondition({from, true});
    for (task::FactId f : extra) b.add_precondition({f, true});
    b.add_effect(to, true);
    b.add_effect(from, false);
  };
  move("move-a-b", d.at_a, d.at_b, {});
  move("move-b-a", d.at_b, d.at_a, {});
  move("move-b-c", d.at_b, d.at_c, {d.open});
  if (conditional_key) {
    // "grab": picks the key up only when the robot is at A (a conditional effect).
    b.begin_operator("grab", {}, 1);
    const task::Literal at_a{d.at_a, true};
    const task::FactId key = d.key;
    b.add_conditional_effect(std::span<const task::Literal>(&at_a, 1), std::span<const task::FactId>(&key, 1), {});
  } else {
    b.begin_operator("pick-key", {}, 1);
    b.add_precondition({d.at_a, true});
    b.add_effect(d.key, true);
  }
  b.begin_operator("open-door", {}, 1);
  b.add_precondition({d.at_b, true});
  b.add_precondition({d.key, true});
  b.add_effect(d.open, true);
  b.set_initial({d.at_a});
  b.set_goal(std::move(goal));
  d.task = b.finish();
  return d;
}

std::vector<std::pair<task::FactId, task::FactId>> orderings(const LandmarkGraph& g, OrderingKind kind) {
  std::vector<std::pair<task::FactId, task::FactId>> out;
  for (const landmarks::Ordering& o : g.orderings())
    if (o.kind == kind) out.emplace_back(g.landmark(o.from).fact, g.landmark(o.to).fact);
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<task::FactId> landmark_facts(const LandmarkGraph& g) {
  std::vector<task::FactId> facts;
  for (std::uint32_t i = 0; i < g.size(); ++i) facts.push_back(g.landmark(i).fact);
  std::sort(facts.begin(), facts.end());
  return facts;
}

// The landmark count along a walk from the initial state.
struct CountWalk {
  CountWalk(const task::Task& t, const LandmarkGraph& g)
      : compiled(t),
        transition(compiled),
        count(compiled, g, true),
        state(compiled.layout.words()),
        next(state.size()),
        accepted(count.words()),
        after(count.words()) {
    transition.initial_state(state.data());
    count.initial(state.data(), accepted.data());
  }
  std::int64_t estimate() { return count.evaluate(state.data(), accepted.data()); }
  // Applies `op` and carries the accepted landmarks over.
  void step(task::OperatorId op) {
    transition.apply(state.data(), op, next.data());
    count.progress(accepted.data(), next.data(), after.data());
    state.swap(next);
    accepted.swap(after);
  }
  detail::CompiledTask compiled;
  detail::Transition transition;
  landmarks::LandmarkCount count;
  std::vector<detail::Word> state, next;
  std::vector<std::uint64_t> accepted, after;
};

TEST(Landmarks, DoorTaskLandmarksAndGreedyNecessaryOrderings) {
  for (bool conditional : {false, true}) {
    SCOPED_TRACE(conditional ? "key by a conditional effect" : "key by a precondition");
    const DoorTask probe = door_task({{0, true}}, conditional);  // fact ids do not depend on the goal
    const DoorTask t = door_task({{probe.at_c, true}}, conditional);
    const LandmarkGraph g(t.task);
    EXPECT_FALSE(g.unreachable_landmark());
    EXPECT_EQ(landmark_facts(g), (std::vector<task::FactId>{t.at_a, t.at_b, t.at_c, t.key, t.open}));
    // at-c <- move-b-c (at-b, door-open); door-open <- open-door (at-b, have-key); at-b <- move-a-b (at-a);
    // have-key <- pick-key (at-a), or grab's conditional effect, whose condition at-a counts as a precondition.
    std::vector<std::pair<task::FactId, task::FactId>> expected{{t.at_a, t.at_b}, {t.at_a, t.key}, {t.at_b, t.at_c},
                                                                {t.at_b, t.open}, {t.key, t.open}, {t.open, t.at_c}};
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(orderings(g, OrderingKind::greedy_necessary), expected);
    // C cannot be reached without the key first: a natural ordering (move-b-c itself does not need the key).
    const auto natural = orderings(g, OrderingKind::natural);
    EXPECT_NE(std::find(natural.begin(), natural.end(), std::make_pair(t.key, t.at_c)), natural.end());
    EXPECT_EQ(g.landmark(g.of_fact(t.at_c)).goal, true);
    EXPECT_EQ(g.landmark(g.of_fact(t.at_a)).initially_true, true);
  }
}

TEST(Landmarks, ReasonableOrderingBeforeAGoalThatMustBeLeft) {
  // A star: the robot at A can go to B or to C; a lamp is switched on at C. Goals: the robot at B and the lamp
  // on. Reaching C gives up B, so C is reasonably ordered before the goal at-b, and at-b reached first is not
  // accepted (it will have to be reached again).
  task::TaskBuilder b;
  const task::FactId at_a = b.add_fact("at-a"), at_b = b.add_fact("at-b"), at_c = b.add_fact("at-c");
  const task::FactId lamp = b.add_fact("lamp-on");
  b.add_variable("at", {at_a, at_b, at_c}, false);
  auto move = [&](const char* name, task::FactId from, task::FactId to) {
    b.begin_operator(name, {}, 1);
    b.add_precondition({from, true});
    b.add_effect(to, true);
    b.add_effect(from, false);
  };
  move("move-a-b", at_a, at_b);
  move("move-b-a", at_b, at_a);
  move("move-a-c", at_a, at_c);
  move("move-c-a", at_c, at_a);
  b.begin_operator("switch-on", {}, 1);
  b.add_precondition({at_c, true});
  b.add_effect(lamp, true);
  b.set_initial({at_a});
  b.set_goal({{at_b, true}, {lamp, true}});
  const task::Task t = b.finish();
  const LandmarkGraph g(t);
  EXPECT_EQ(landmark_facts(g), (std::vector<task::FactId>{at_a, at_b, at_c, lamp}));
  const auto reasonable = orderings(g, OrderingKind::reasonable);
  EXPECT_NE(std::find(reasonable.begin(), reasonable.end(), std::make_pair(at_c, at_b)), reasonable.end());

  CountWalk walk(t, g);
  EXPECT_EQ(walk.estimate(), 3);
  // move-a-b: at-b holds but is not accepted (C comes first), and at-a, left for B, is required again (at-c
  // needs it): 3 + 1. Accepting at-b would have given 2 + 1.
  walk.step(0);
  EXPECT_EQ(walk.estimate(), 4);
}

TEST(Landmarks, AchieversNeedingOneFactOfAPredicateEachGiveADisjunctiveLandmark) {
  // The goal is reached by report-a (needs the sample of A) or report-b (the sample of B); the samples come from
  // take-a and take-b, which spend the one sampling token. Neither sample is a landmark, their disjunction is;
  // it is ordered before the goal, holds once one sample holds, and the token (shared by both takers) is a
  // simple landmark below it.
  task::TaskBuilder b;
  const std::string of_a[] = {"a"}, of_b[] = {"b"};
  const task::FactId token = b.add_fact("(token)", "token", {}), sample_a = b.add_fact("(sample a)", "sample", of_a);
  const task::FactId sample_b = b.add_fact("(sample b)", "sample", of_b);
  const task::FactId done = b.add_fact("(reported)", "reported", {});
  auto op = [&](const char* name, std::vector<task::FactId> pre, task::FactId add, bool spends_token) {
    b.begin_operator(name, {}, 1);
    for (task::FactId f : pre) b.add_precondition({f, true});
    b.add_effect(add, true);
    if (spends_token) b.add_effect(token, false);
  };
  op("take-a", {token}, sample_a, true);
  op("take-b", {token}, sample_b, true);
  op("report-a", {sample_a}, done, false);
  op("report-b", {sample_b}, done, false);
  b.set_initial({token});
  b.set_goal({{done, true}});
  const task::Task t = b.finish();
  const LandmarkGraph g(t);
  ASSERT_EQ(g.size(), 3U);
  std::uint32_t disjunction = LandmarkGraph::no_landmark;
  for (std::uint32_t i = 0; i < g.size(); ++i)
    if (g.landmark(i).disjunctive()) disjunction = i;
  ASSERT_NE(disjunction, LandmarkGraph::no_landmark);
  EXPECT_EQ(g.landmark(disjunction).facts, (std::vector<task::FactId>{sample_a, sample_b}));
  EXPECT_EQ(g.of_fact(sample_a), LandmarkGraph::no_landmark);
  EXPECT_TRUE(g.has_ordering(disjunction, g.of_fact(done), OrderingKind::greedy_necessary));
  EXPECT_EQ(g.landmark(disjunction).achievers.size(), 2U);

  CountWalk walk(t, g);
  EXPECT_EQ(walk.estimate(), 2);  // the disjunction and the goal
  std::vector<std::uint32_t> preferred;
  walk.count.preferred(walk.state.data(), std::vector<std::uint32_t>{0, 1}, preferred);
  EXPECT_EQ(preferred.size(), 2U);  // either taker achieves the disjunction
  walk.step(1);                     // take-b
  EXPECT_EQ(walk.estimate(), 1);
}

TEST(Landmarks, OnlyAFalseGoalWithoutAchieversIsADeadEnd) {
  // use spends the token and makes b and c true at once; c is also made by make-c. Goals b, c and e (finish).
  // After use, b holds but is not accepted (its natural predecessor c was not accepted before), so the token
  // counts as required again for b; it has no achiever, yet the state is one step from the goal. Spoiling the
  // goal keep, which nothing makes true again, is a dead end.
  task::TaskBuilder b;
  const task::FactId token = b.add_fact("(token)"), fact_b = b.add_fact("(b)"), fact_c = b.add_fact("(c)");
  const task::FactId x = b.add_fact("(x)"), e = b.add_fact("(e)"), keep = b.add_fact("(keep)");
  b.begin_operator("use", {}, 1);
  b.add_precondition({token, true});
  b.add_effect(fact_b, true);
  b.add_effect(fact_c, true);
  b.add_effect(token, false);
  b.begin_operator("make-c", {}, 1);
  b.add_precondition({x, true});
  b.add_effect(fact_c, true);
  b.begin_operator("finish", {}, 1);
  b.add_effect(e, true);
  b.begin_operator("spoil", {}, 1);
  b.add_effect(keep, false);
  b.set_initial({token, x, keep});
  b.set_goal({{fact_b, true}, {fact_c, true}, {e, true}, {keep, true}});
  const task::Task t = b.finish();
  const LandmarkGraph g(t);
  ASSERT_NE(g.of_fact(token), LandmarkGraph::no_landmark);
  EXPECT_TRUE(g.has_ordering(g.of_fact(fact_c), g.of_fact(fact_b), OrderingKind::natural));
  CountWalk walk(t, g);
  walk.step(0);  // use
  EXPECT_NE(walk.estimate(), search::Heuristic::dead_end);
  walk.step(3);  // spoil
  EXPECT_EQ(walk.estimate(), search::Heuristic::dead_end);
}

TEST(Landmarks, UnreachableGoalIsReported) {
  task::TaskBuilder b;
  const task::FactId here = b.add_fact("here");
  const task::FactId there = b.add_fact("there");
  b.set_initial({here});
  b.set_goal({{there, true}});
  const LandmarkGraph g(b.finish());
  EXPECT_TRUE(g.unreachable_landmark());
}

TEST(Landmarks, CountFollowsAcceptedLandmarksAlongAPath) {
  const DoorTask probe = door_task({{0, true}});
  const DoorTask t = door_task({{probe.at_c, true}});
  const LandmarkGraph g(t.task);
  CountWalk walk(t.task, g);
  EXPECT_EQ(walk.estimate(), 4);  // all but at-a
  // The preferred operator achieves a landmark whose predecessors are accepted: pick-key or move-a-b.
  auto op_named = [&](std::string_view name) {
    for (task::OperatorId o = 0; o < t.task.num_operators(); ++o)
      if (t.task.op(o).name == name) return o;
    return task::OperatorId{0};
  };
  std::vector<std::uint32_t> preferred;
  walk.count.preferred(walk.state.data(), std::vector<std::uint32_t>{op_named("move-a-b"), op_named("pick-key")},
                       preferred);
  EXPECT_EQ(preferred.size(), 2U);
  // Walk: move-a-b first: at-b is accepted, but at-a is now required again (the key, not yet accepted, needs
  // it), so the estimate stays 3 + 1; back at A, at-b is required again in turn (door-open needs it).
  walk.step(op_named("move-a-b"));
  EXPECT_EQ(walk.estimate(), 4);
  walk.step(op_named("move-b-a"));
  EXPECT_EQ(walk.estimate(), 4);  // 3 not accepted + at-b required again
  walk.step(op_named("pick-key"));
  EXPECT_EQ(walk.estimate(), 3);  // at-c, door-open + at-b required again
  for (const char* name : {"move-a-b", "open-door", "move-b-c"}) walk.step(op_named(name));
  EXPECT_TRUE(walk.compiled.is_goal(walk.state.data()));
  EXPECT_EQ(walk.estimate(), 0);
}

TEST(Landmarks, LamaSolvesTheBundledClassicDomainsWithValidPlans) {
  for (const char* domain : {"blocksworld", "briefcase", "gripper", "towers-derived", "travel-costs"}) {
    for (const char* problem : {"p01", "p02"}) {
      SCOPED_TRACE(std::string(domain) + "/" + problem);
      const std::string dir = std::string("domains/classic/") + domain + "/";
      const testing::LoadedTask loaded =
          testing::load_task(testing::source_path(dir + "domain.pddl"), testing::source_path(dir + problem + ".pddl"));
      for (bool anytime : {false, true}) {
        SearchOptions options;
        options.engine = "lama";
        options.anytime = anytime;
        options.limits.time_seconds = 20;
        const SearchResult result = solve(loaded.task, options);
        ASSERT_EQ(result.status, Status::solved) << result.message;
        const plan::ValidationResult verdict = testing::validate_plan(loaded, result.plan);
        EXPECT_TRUE(verdict.valid) << verdict.summary();
      }
    }
  }
}

}  // namespace
}  // namespace artiplan::search
