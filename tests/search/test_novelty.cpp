// Width-2 novelty in BFWS (evaluators.hpp): a successor in its parent's partition is counted only over the pairs
// that touch a changed variable. That must give the same novelty, and leave the same tables, as counting every
// pair: two evaluators fed the same states, one told the parents and one not, must agree on every key.

#include <gtest/gtest.h>

#include <deque>
#include <set>

#include "search/evaluators.hpp"
#include "search/heuristics/factories.hpp"
#include "search/successor_generator.hpp"
#include "search/transition.hpp"
#include "search_test_support.hpp"

namespace artiplan::search {
namespace {

// Three rooms, five balls, one gripper hand: enough states for the partitions (unmet goals, relaxed-plan atoms
// reached) to change along many arcs and stay the same along others.
const char* const domain = R"(
(define (domain one-hand)
  (:requirements :strips :typing)
  (:types ball room)
  (:predicates (at ?b - ball ?r - room) (robot ?r - room) (holding ?b - ball) (free))
  (:action move :parameters (?from ?to - room) :precondition (robot ?from)
    :effect (and (not (robot ?from)) (robot ?to)))
  (:action pick :parameters (?b - ball ?r - room) :precondition (and (at ?b ?r) (robot ?r) (free))
    :effect (and (not (at ?b ?r)) (not (free)) (holding ?b)))
  (:action drop :parameters (?b - ball ?r - room) :precondition (and (holding ?b) (robot ?r))
    :effect (and (not (holding ?b)) (free) (at ?b ?r))))
)";
const char* const problem = R"(
(define (problem p) (:domain one-hand)
  (:objects b1 b2 b3 b4 b5 - ball left middle right - room)
  (:init (at b1 left) (at b2 left) (at b3 left) (at b4 right) (at b5 middle) (robot left) (free))
  (:goal (and (at b1 right) (at b2 right) (at b4 left) (at b5 left))))
)";

TEST(WidthNovelty, CountingFromTheParentGivesTheSameKeysAsCountingEveryPair) {
  const testing::LoadedTask loaded = testing::load_task_strings(domain, problem);
  const detail::CompiledTask compiled(loaded.task);
  const std::unique_ptr<Heuristic> ff = heuristics::make_ff(loaded.task, true);
  const std::vector<detail::Assignment> relaxed = detail::initial_relaxed_plan_atoms(compiled, ff.get());
  ASSERT_FALSE(relaxed.empty());
  detail::WidthEvaluator incremental(compiled, 2, relaxed), full(compiled, 2, relaxed);
  const detail::SuccessorGenerator generator(compiled);
  detail::Transition transition(compiled);
  using State = std::vector<detail::Word>;
  State initial(compiled.layout.words());
  transition.initial_state(initial.data());
  detail::Key with_parent{}, without_parent{};
  ASSERT_TRUE(incremental.evaluate(initial.data(), nullptr, 0, with_parent));
  ASSERT_TRUE(full.evaluate(initial.data(), nullptr, 0, without_parent));
  // Breadth-first over the whole space: every state is evaluated once, after its parent.
  std::set<State> seen{initial};
  std::deque<State> queue{initial};
  std::vector<std::uint32_t> ops;
  std::set<std::int64_t> novelties;
  std::size_t compared = 0;
  while (!queue.empty()) {
    const State state = queue.front();
    queue.pop_front();
    generator.applicable(state.data(), ops);
    for (const std::uint32_t op : ops) {
      State next(state.size());
      transition.apply(state.data(), op, next.data());
      if (!seen.insert(next).second) continue;
      ASSERT_TRUE(incremental.evaluate(next.data(), state.data(), 0, with_parent));
      ASSERT_TRUE(full.evaluate(next.data(), nullptr, 0, without_parent));
      EXPECT_EQ(with_parent, without_parent) << "state " << compared;
      novelties.insert(with_parent[0]);
      ++compared;
      queue.push_back(next);
    }
  }
  EXPECT_GT(compared, 1000U);
  EXPECT_EQ(novelties, (std::set<std::int64_t>{1, 2, 3}));  // every novelty occurs, so the pairs were tested
}

}  // namespace
}  // namespace artiplan::search
