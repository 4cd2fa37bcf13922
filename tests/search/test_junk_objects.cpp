// Junk objects (junk_objects.hpp) and dead ends (idle_variables.hpp): what breadth-first search over symmetric
// states forgets, and what that costs it (completeness, with junk pruning only).

#include <gtest/gtest.h>

#include "search/idle_variables.hpp"
#include "search/object_symmetry.hpp"
#include "search/transition.hpp"
#include "search_test_support.hpp"

namespace artiplan::search {
namespace {

// A porter walks with flasks of water: every walk empties one flask it carries. It takes full flasks from the top
// of a stack, and can carry as many as it has free levels, so a far place needs flasks left on the way. An empty
// flask can only be carried about.
const char* const porter_domain = R"(
(define (domain porter)
  (:requirements :strips :typing)
  (:types porter flask place level)
  (:predicates (at ?p - porter ?l - place) (lies ?f - flask ?l - place) (carries ?p - porter ?f - flask)
               (full ?f - flask) (free ?p - porter ?n - level) (less ?n1 ?n2 - level)
               (top ?f - flask) (above ?f ?g - flask) (stack ?l - place)
               (road ?a ?b - place) (visited ?l - place))
  (:action unstack
    :parameters (?p - porter ?f ?g - flask ?l - place ?n1 ?n2 - level)
    :precondition (and (at ?p ?l) (stack ?l) (top ?f) (above ?f ?g) (free ?p ?n2) (less ?n1 ?n2))
    :effect (and (carries ?p ?f) (full ?f) (not (top ?f)) (top ?g) (free ?p ?n1) (not (free ?p ?n2))))
  (:action take
    :parameters (?p - porter ?f - flask ?l - place ?n1 ?n2 - level)
    :precondition (and (at ?p ?l) (lies ?f ?l) (free ?p ?n2) (less ?n1 ?n2))
    :effect (and (carries ?p ?f) (not (lies ?f ?l)) (free ?p ?n1) (not (free ?p ?n2))))
  (:action put
    :parameters (?p - porter ?f - flask ?l - place ?n1 ?n2 - level)
    :precondition (and (at ?p ?l) (carries ?p ?f) (free ?p ?n1) (less ?n1 ?n2))
    :effect (and (lies ?f ?l) (not (carries ?p ?f)) (free ?p ?n2) (not (free ?p ?n1))))
  (:action walk
    :parameters (?p - porter ?f - flask ?a ?b - place)
    :precondition (and (at ?p ?a) (road ?a ?b) (carries ?p ?f) (full ?f))
    :effect (and (at ?p ?b) (not (at ?p ?a)) (not (full ?f)) (visited ?b))))
)";

// To the far place and back is four walks; three flasks at a time, so one must wait half-way.
std::string porter_problem(int flasks) {
  std::string objects = " bottom", init = " (top f1)";
  for (int i = 1; i <= flasks; ++i) {
    objects += " f" + std::to_string(i);
    init +=
        " (above f" + std::to_string(i) + (i == flasks ? std::string(" bottom)") : " f" + std::to_string(i + 1) + ")");
  }
  return "(define (problem walk) (:domain porter) (:objects p - porter" + objects +
         " - flask base mid far - place n0 n1 n2 n3 - level) (:init (at p base) (stack base) (free p n3)"
         " (less n0 n1) (less n1 n2) (less n2 n3) (road base mid) (road mid base) (road mid far) (road far mid)" +
         init + ") (:goal (and (visited far) (at p base))))";
}

struct Porter {
  explicit Porter(int flasks) : loaded(testing::load_task_strings(porter_domain, porter_problem(flasks))) {}
  testing::LoadedTask loaded;
  detail::CompiledTask compiled{loaded.task};
  detail::Transition transition{compiled};

  std::vector<detail::Word> after(const std::vector<std::pair<std::string, std::vector<std::string>>>& steps) {
    std::vector<detail::Word> state(compiled.layout.words()), next(state.size());
    transition.initial_state(state.data());
    for (const auto& [name, arguments] : steps) {
      const task::OperatorId op = testing::operator_named(loaded.task, name, arguments);
      EXPECT_TRUE(compiled.satisfied(state.data(), compiled.operators[op].precondition)) << name;
      transition.apply(state.data(), op, next.data());
      state.swap(next);
    }
    return state;
  }
  [[nodiscard]] bool holds(const std::vector<detail::Word>& state, const std::string& predicate,
                           const std::vector<std::string>& arguments) const {
    for (task::FactId f = 0; f < loaded.task.num_facts(); ++f) {
      const task::AtomView atom = loaded.task.atom(f);
      if (atom.predicate == predicate &&
          std::equal(arguments.begin(), arguments.end(), atom.arguments.begin(), atom.arguments.end()))
        return compiled.layout.get(state.data(), loaded.task.fact(f).variable) == loaded.task.fact(f).value;
    }
    ADD_FAILURE() << "no fact " << predicate;
    return false;
  }
  SearchResult bfs(EngineOptions engine_options) const {
    SearchOptions options;
    options.engine = "bfs";
    options.decompose = false;
    options.engine_options = std::move(engine_options);
    return solve(loaded.task, options);
  }
};

// Takes three flasks, walks to mid and back, leaving one full flask at mid.
const std::vector<std::pair<std::string, std::vector<std::string>>> first_trip = {
    {"unstack", {"p", "f1", "f2", "base", "n2", "n3"}},
    {"unstack", {"p", "f2", "f3", "base", "n1", "n2"}},
    {"unstack", {"p", "f3", "f4", "base", "n0", "n1"}},
    {"walk", {"p", "f1", "base", "mid"}},
    {"put", {"p", "f2", "mid", "n0", "n1"}},
    {"walk", {"p", "f3", "mid", "base"}},
    {"put", {"p", "f1", "base", "n1", "n2"}}};

TEST(JunkObjects, AnEmptyFlaskPutDownIsForgottenAndOneStillCarriedIsKept) {
  Porter w(6);
  detail::IdleVariables idle(w.compiled);
  const detail::ObjectSymmetry symmetry(w.compiled);
  ASSERT_TRUE(symmetry.has_carried_spares());  // the flasks out of the stack form a guarded clique
  // The flasks, with the operators naming them (in this domain every one names its flask as an argument).
  const std::vector<std::string> flasks{"f1", "f2", "f3", "f4", "f5", "f6"};
  std::vector<std::vector<std::uint32_t>> naming(flasks.size());
  for (task::OperatorId op = 0; op < w.loaded.task.num_operators(); ++op)
    for (const std::string& argument : w.loaded.task.op(op).arguments)
      for (std::size_t i = 0; i < flasks.size(); ++i)
        if (argument == flasks[i] && (naming[i].empty() || naming[i].back() != op)) naming[i].push_back(op);
  idle.set_interchangeable(flasks, naming);
  ASSERT_TRUE(idle.has_carried_spares());
  detail::IdleVariables::Workspace workspace;
  std::vector<detail::Word> state = w.after(first_trip);
  ASSERT_TRUE(w.holds(state, "lies", {"f1", "base"}));
  std::vector<detail::Word> idle_only = state;
  idle.clear_idle(idle_only.data(), workspace, nullptr, detail::IdleVariables::Clearing::idle);
  EXPECT_TRUE(w.holds(idle_only, "lies", {"f1", "base"}));  // a step can still pick it up
  idle.clear_idle(state.data(), workspace, nullptr, detail::IdleVariables::Clearing::idle_and_junk);
  EXPECT_FALSE(w.holds(state, "lies", {"f1", "base"}));  // empty and put down: forgotten
  EXPECT_TRUE(w.holds(state, "carries", {"p", "f3"}));   // empty but carried: putting it down frees a level
  EXPECT_TRUE(w.holds(state, "lies", {"f2", "mid"}));    // full: a walk can use it
  EXPECT_TRUE(w.holds(state, "top", {"f4"}));
}

TEST(JunkObjects, BreadthFirstSearchWithJunkPrunedFindsAValidPlanOverFewerStates) {
  Porter w(6);
  const SearchResult symmetric = w.bfs({{"symmetry", true}});
  const SearchResult junk = w.bfs({{"junk", true}});
  ASSERT_EQ(symmetric.status, Status::solved) << symmetric.message;
  ASSERT_EQ(junk.status, Status::solved) << junk.message;
  EXPECT_LT(junk.statistics.states, symmetric.statistics.states);
  for (const SearchResult* result : {&symmetric, &junk}) {
    const plan::ValidationResult check = testing::validate_plan(w.loaded, result->plan);
    EXPECT_TRUE(check.valid) << check.failed_condition;
  }
}

TEST(JunkObjects, ExhaustingTheSearchWithJunkPrunedProvesNothing) {
  Porter w(3);  // three flasks cannot take the porter to far and back
  const SearchResult symmetric = w.bfs({{"symmetry", true}});
  const SearchResult junk = w.bfs({{"junk", true}});
  EXPECT_EQ(symmetric.status, Status::unsolvable) << symmetric.message;
  EXPECT_EQ(junk.status, Status::not_found) << junk.message;
  // From a state where every flask is empty, the goal is out of reach even in the delete relaxation: those
  // dead ends are not stored.
  EXPECT_GT(symmetric.statistics.pruned, 0U);
}

}  // namespace
}  // namespace artiplan::search
