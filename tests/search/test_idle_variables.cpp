// Idle variables (idle_variables.hpp): what no step that can still apply reads is cleared, and clearing it
// changes neither which steps apply nor where they lead.

#include <gtest/gtest.h>

#include <random>

#include "search/idle_variables.hpp"
#include "search/successor_generator.hpp"
#include "search/transition.hpp"
#include "search_test_support.hpp"

namespace artiplan::search {
namespace {

// Workers take copies of tools where they lie, fix places with them and drop them; a retired worker can never
// act again, so what it still holds is out of the game.
const char* const workshop_domain = R"(
(define (domain workshop)
  (:requirements :strips :typing)
  (:types worker tool place)
  (:predicates (at ?w - worker ?p - place) (working ?w - worker) (retired ?w - worker)
               (holds ?w - worker ?t - tool) (lying ?t - tool ?p - place) (fixed ?p - place))
  (:action take
    :parameters (?w - worker ?t - tool ?p - place)
    :precondition (and (working ?w) (at ?w ?p) (lying ?t ?p))
    :effect (holds ?w ?t))
  (:action drop
    :parameters (?w - worker ?t - tool)
    :precondition (and (working ?w) (holds ?w ?t))
    :effect (not (holds ?w ?t)))
  (:action walk
    :parameters (?w - worker ?from ?to - place)
    :precondition (and (working ?w) (at ?w ?from))
    :effect (and (at ?w ?to) (not (at ?w ?from))))
  (:action fix
    :parameters (?w - worker ?t - tool ?p - place)
    :precondition (and (working ?w) (at ?w ?p) (holds ?w ?t))
    :effect (fixed ?p))
  (:action retire
    :parameters (?w - worker)
    :precondition (working ?w)
    :effect (and (retired ?w) (not (working ?w)))))
)";
const char* const workshop_problem = R"(
(define (problem p) (:domain workshop)
  (:objects w1 w2 - worker t1 t2 t3 - tool p q r - place)
  (:init (working w1) (working w2) (at w1 p) (at w2 p) (lying t1 p) (lying t2 p) (lying t3 q))
  (:goal (and (fixed q) (fixed r) (retired w1) (retired w2))))
)";

struct Workshop {
  testing::LoadedTask loaded = testing::load_task_strings(workshop_domain, workshop_problem);
  detail::CompiledTask compiled{loaded.task};
  detail::Transition transition{compiled};
  detail::IdleVariables idle{compiled};

  std::vector<detail::Word> after(const std::vector<std::pair<std::string, std::vector<std::string>>>& steps) {
    std::vector<detail::Word> state(compiled.layout.words()), next(state.size());
    transition.initial_state(state.data());
    for (const auto& [name, arguments] : steps) {
      transition.apply(state.data(), testing::operator_named(loaded.task, name, arguments), next.data());
      state.swap(next);
    }
    return state;
  }
  std::uint32_t var_of(const std::string& predicate, const std::vector<std::string>& arguments) const {
    for (task::FactId f = 0; f < loaded.task.num_facts(); ++f) {
      const task::AtomView atom = loaded.task.atom(f);
      if (atom.predicate == predicate &&
          std::equal(arguments.begin(), arguments.end(), atom.arguments.begin(), atom.arguments.end()))
        return loaded.task.fact(f).variable;
    }
    ADD_FAILURE() << "no fact " << predicate;
    return 0;
  }
};

TEST(IdleVariables, TheToolARetiredWorkerHoldsIsCleared) {
  Workshop w;
  ASSERT_FALSE(w.idle.empty());
  detail::IdleVariables::Workspace workspace;
  const std::uint32_t holds = w.var_of("holds", {"w1", "t1"});
  // Still working: w1 may drop the tool or fix with it, so nothing is cleared.
  std::vector<detail::Word> working = w.after({{"take", {"w1", "t1", "p"}}});
  const std::vector<detail::Word> before = working;
  w.idle.clear_idle(working.data(), workspace);
  EXPECT_EQ(working, before);
  // Retired: no step can read what w1 holds again.
  std::vector<detail::Word> retired = w.after({{"take", {"w1", "t1", "p"}}, {"retire", {"w1"}}});
  EXPECT_NE(w.compiled.layout.get(retired.data(), holds), w.compiled.none_value[holds]);
  w.idle.clear_idle(retired.data(), workspace);
  EXPECT_EQ(w.compiled.layout.get(retired.data(), holds), w.compiled.none_value[holds]);
  // What w2 holds stays: w2 still works.
  std::vector<detail::Word> both =
      w.after({{"take", {"w1", "t1", "p"}}, {"take", {"w2", "t2", "p"}}, {"retire", {"w1"}}});
  w.idle.clear_idle(both.data(), workspace);
  const std::uint32_t holds2 = w.var_of("holds", {"w2", "t2"});
  EXPECT_NE(w.compiled.layout.get(both.data(), holds2), w.compiled.none_value[holds2]);
}

TEST(IdleVariables, WhereARetiredWorkerStandsIsFrozen) {
  // The place has no "none" value, and every step that reads it needs the worker working: once retired, the
  // place is set to its first value, so retiring at p or at q leads to one state.
  Workshop w;
  detail::IdleVariables::Workspace workspace;
  std::vector<detail::Word> at_p = w.after({{"retire", {"w1"}}});
  std::vector<detail::Word> at_q = w.after({{"walk", {"w1", "p", "q"}}, {"retire", {"w1"}}});
  ASSERT_NE(at_p, at_q);
  w.idle.clear_idle(at_p.data(), workspace);
  w.idle.clear_idle(at_q.data(), workspace);
  EXPECT_EQ(at_p, at_q);
  // w2 still works: where it stands stays.
  std::vector<detail::Word> w2_at_q = w.after({{"walk", {"w2", "p", "q"}}, {"retire", {"w1"}}});
  w.idle.clear_idle(w2_at_q.data(), workspace);
  EXPECT_NE(w2_at_q, at_p);
}

TEST(IdleVariables, ClearingKeepsTheApplicableStepsAndTheirSuccessors) {
  // Random walks: in every state, the cleared state has the same applicable operators, and their successors
  // agree once cleared too.
  Workshop w;
  const detail::SuccessorGenerator generator(w.compiled);
  detail::IdleVariables::Workspace workspace;
  std::mt19937 random(7);
  std::vector<std::uint32_t> ops, cleared_ops;
  std::size_t states_changed = 0;
  for (int walk = 0; walk < 200; ++walk) {
    std::vector<detail::Word> state = w.after({}), next(state.size()), next_cleared(state.size());
    for (int step = 0; step < 12; ++step) {
      std::vector<detail::Word> cleared = state;
      w.idle.clear_idle(cleared.data(), workspace);
      states_changed += cleared != state ? 1 : 0;
      generator.applicable(state.data(), ops);
      generator.applicable(cleared.data(), cleared_ops);
      ASSERT_EQ(ops, cleared_ops);
      if (ops.empty()) break;
      for (const std::uint32_t op : ops) {
        w.transition.apply(state.data(), op, next.data());
        w.transition.apply(cleared.data(), op, next_cleared.data());
        w.idle.clear_idle(next.data(), workspace);
        w.idle.clear_idle(next_cleared.data(), workspace);
        ASSERT_EQ(next, next_cleared);
      }
      w.transition.apply(state.data(), ops[random() % ops.size()], next.data());
      state.swap(next);
    }
  }
  EXPECT_GT(states_changed, 0U);  // the walks did reach states with something to clear
}

TEST(IdleVariables, BreadthFirstOverClearedStatesKeepsOptimalLengthAndValidity) {
  Workshop w;
  SearchOptions options;
  options.engine = "bfs";
  options.decompose = false;
  const SearchResult plain = solve(w.loaded.task, options);
  options.engine_options = {{"symmetry", true}};
  const SearchResult reduced = solve(w.loaded.task, options);
  ASSERT_EQ(plain.status, Status::solved) << plain.message;
  ASSERT_EQ(reduced.status, Status::solved) << reduced.message;
  EXPECT_EQ(reduced.plan.size(), plain.plan.size());
  EXPECT_LT(reduced.statistics.states, plain.statistics.states);
  const plan::ValidationResult check = testing::validate_plan(w.loaded, reduced.plan);
  EXPECT_TRUE(check.valid) << check.failed_condition;
}

}  // namespace
}  // namespace artiplan::search
