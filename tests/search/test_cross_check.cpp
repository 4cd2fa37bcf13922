// Cross-checks of the packed-state successor generator: on random walks, the applicable operators equal a
// brute-force scan and each successor equals a set-based application (random tasks with conditional
// effects, negative conditions and axioms), and, on the bundled PDDL domains, what the lifted validator
// computes.

#include <gtest/gtest.h>

#include <random>

#include "artiplan/search/state_space.hpp"
#include "search_test_support.hpp"

namespace artiplan::search {
namespace {

using task::FactId;
using task::Literal;
using testing::FactSet;

/// A random task over binary facts plus one four-valued variable moved by shift effects.
task::Task random_task(std::mt19937& rng) {
  task::TaskBuilder b;
  const int num_facts = 7;
  std::vector<FactId> facts;
  for (int i = 0; i < num_facts; ++i) facts.push_back(b.add_fact("f" + std::to_string(i)));
  std::vector<FactId> x;
  for (int i = 0; i < 4; ++i) x.push_back(b.add_fact("x" + std::to_string(i)));
  b.add_variable("x", x, false);
  std::vector<FactId> derived;
  for (int i = 0; i < 3; ++i) derived.push_back(b.add_fact("d" + std::to_string(i), true));

  std::uniform_int_distribution<int> pick(0, num_facts - 1), coin(0, 1), small(0, 2);
  auto literal = [&] { return Literal{facts[pick(rng)], coin(rng) == 1}; };
  for (int o = 0; o < 12; ++o) {
    b.begin_operator("op" + std::to_string(o), {}, 1 + small(rng));
    for (int i = small(rng); i > 0; --i) b.add_precondition(literal());
    if (o % 4 == 0) b.add_precondition({derived[0], coin(rng) == 1});
    for (int i = small(rng); i > 0; --i) b.add_effect(facts[pick(rng)], true);
    for (int i = small(rng); i > 0; --i) b.add_effect(facts[pick(rng)], false);
    for (int e = small(rng) + 1; e > 0; --e) {
      std::vector<Literal> cond;
      for (int i = small(rng); i > 0; --i) cond.push_back(literal());
      if (coin(rng) == 1) cond.push_back({x[small(rng)], true});
      std::vector<FactId> add, del;
      for (int i = small(rng); i > 0; --i) add.push_back(facts[pick(rng)]);
      for (int i = small(rng); i > 0; --i) del.push_back(facts[pick(rng)]);
      b.add_conditional_effect(cond, add, del);
    }
    if (o % 3 == 0) {  // "if x = xi then x := x(i+step)" for every i: a whole-variable shift
      const int step = 1 + small(rng);
      for (int i = 0; i < 4; ++i) {
        const Literal cond[] = {{x[i], true}};
        const FactId add[] = {x[(i + step) % 4]}, del[] = {x[i]};
        b.add_conditional_effect(cond, add, del);
      }
    }
  }
  const Literal d0[] = {{facts[0], true}, {facts[1], false}};
  b.add_axiom(derived[0], d0, 0);
  const Literal d1[] = {{derived[0], true}, {x[2], true}};
  b.add_axiom(derived[1], d1, 0);
  const Literal d1b[] = {{facts[2], true}};
  b.add_axiom(derived[1], d1b, 0);
  const Literal d2[] = {{derived[1], false}, {facts[3], true}};
  b.add_axiom(derived[2], d2, 1);
  std::vector<FactId> init{x[0]};
  for (int i = 0; i < num_facts; ++i)
    if (coin(rng) == 1) init.push_back(facts[i]);
  b.set_initial(init);
  b.set_goal({{facts[4], true}, {derived[2], true}});
  return b.finish();
}

void random_walk_against_reference(const task::Task& t, std::mt19937& rng, int steps) {
  testing::ReferenceModel reference(t);
  StateSpace space(t);
  auto state = space.initial_state();
  FactSet expected = reference.initial();
  std::vector<task::OperatorId> ops;
  for (int step = 0; step < steps; ++step) {
    const std::vector<FactId> facts = space.true_facts(state);
    ASSERT_EQ(FactSet(facts.begin(), facts.end()), expected) << "step " << step;
    ASSERT_EQ(space.is_goal(state), reference.is_goal(expected));
    space.applicable_operators(state, ops);
    ASSERT_EQ(ops, reference.applicable(expected)) << "step " << step;
    if (ops.empty()) return;
    // Check every successor, then walk on along a random one.
    for (task::OperatorId o : ops) {
      const std::vector<FactId> next = space.true_facts(space.successor(state, o));
      ASSERT_EQ(FactSet(next.begin(), next.end()), reference.successor(expected, o))
          << "step " << step << ", " << t.operator_label(o);
    }
    const task::OperatorId o = ops[std::uniform_int_distribution<std::size_t>(0, ops.size() - 1)(rng)];
    state = space.successor(state, o);
    expected = reference.successor(expected, o);
  }
}

TEST(CrossCheck, RandomTasksAgainstSetSemantics) {
  std::mt19937 rng(12345);
  for (int i = 0; i < 150; ++i) {
    const task::Task t = random_task(rng);
    random_walk_against_reference(t, rng, 30);
    if (HasFatalFailure()) {
      ADD_FAILURE() << "random task " << i;
      return;
    }
  }
}

/// Every task fact holds in the planner's state exactly when the validator's state has that atom.
void expect_same_state(const task::Task& t, const std::vector<FactId>& facts, const plan::StateSnapshot& lifted,
                       const std::string& where) {
  std::set<std::string> atoms(lifted.atoms.begin(), lifted.atoms.end());
  atoms.insert(lifted.derived.begin(), lifted.derived.end());
  const FactSet true_facts(facts.begin(), facts.end());
  for (FactId f = 0; f < t.num_facts(); ++f)
    ASSERT_EQ(true_facts.count(f) == 1, atoms.count(t.fact(f).name) == 1) << where << ": " << t.fact(f).name;
}

void random_walk_against_validator(const std::string& domain, const std::string& problem, int steps) {
  const testing::LoadedTask loaded = testing::load_task(testing::source_path(domain), testing::source_path(problem));
  const task::Task& t = loaded.task;
  testing::ReferenceModel reference(t);
  plan::PlanExecutor executor(loaded.domain, loaded.problem);
  ASSERT_TRUE(executor.ok()) << executor.error();
  StateSpace space(t);
  std::mt19937 rng(7);
  auto state = space.initial_state();
  std::vector<task::OperatorId> ops;
  for (int step = 0; step < steps; ++step) {
    expect_same_state(t, space.true_facts(state), executor.state(), problem + " step " + std::to_string(step));
    if (::testing::Test::HasFatalFailure()) return;
    space.applicable_operators(state, ops);
    const std::vector<FactId> facts = space.true_facts(state);
    ASSERT_EQ(ops, reference.applicable(FactSet(facts.begin(), facts.end())));
    if (ops.empty()) return;
    const task::OperatorId o = ops[std::uniform_int_distribution<std::size_t>(0, ops.size() - 1)(rng)];
    const task::OperatorView view = t.op(o);
    plan::PlanStep lifted_step;
    lifted_step.action = std::string(view.name);
    lifted_step.arguments.assign(view.arguments.begin(), view.arguments.end());
    const auto outcome = executor.apply(lifted_step);
    ASSERT_TRUE(outcome.applied()) << t.operator_label(o) << ": " << outcome.reason;
    state = space.successor(state, o);
  }
}

TEST(CrossCheck, ArticulatedModelsAgainstTheValidator) {
  random_walk_against_validator("domains/articulated/basic-domain.pddl", "domains/articulated/basic-3joints-90.pddl", 60);
  random_walk_against_validator("domains/articulated/conditional-domain.pddl",
                                "domains/articulated/conditional-3joints-90.pddl", 60);
}

}  // namespace
}  // namespace artiplan::search
