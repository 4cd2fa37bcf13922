// Heuristic values on small hand-built tasks, each computed by hand in the comments.

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "artiplan/search/heuristic.hpp"
#include "artiplan/task/task.hpp"

namespace {

using artiplan::search::Heuristic;
using artiplan::search::make_heuristic;
using artiplan::task::FactId;
using artiplan::task::Literal;
using artiplan::task::OperatorId;
using artiplan::task::Task;
using artiplan::task::TaskBuilder;

constexpr std::int64_t dead = Heuristic::dead_end;

Literal pos(FactId f) {
  return {f, true};
}
Literal neg(FactId f) {
  return {f, false};
}

struct Op {
  std::vector<Literal> pre;
  std::vector<FactId> add, del;
  std::int64_t cost = 1;
  struct Effect {
    std::vector<Literal> condition;
    std::vector<FactId> add, del;
  };
  std::vector<Effect> effects;
};

OperatorId add_operator(TaskBuilder& b, const std::string& name, const Op& op) {
  const OperatorId id = b.begin_operator(name, {}, op.cost);
  for (const Literal& l : op.pre) b.add_precondition(l);
  for (FactId f : op.add) b.add_effect(f, true);
  for (FactId f : op.del) b.add_effect(f, false);
  for (const Op::Effect& e : op.effects) b.add_conditional_effect(e.condition, e.add, e.del);
  return id;
}

std::int64_t eval(const std::string& name, const Task& task, std::vector<FactId> state, bool unit_costs = false) {
  auto h = make_heuristic(name, task, unit_costs);
  EXPECT_NE(h, nullptr) << name;
  std::sort(state.begin(), state.end());
  return h->evaluate(state);
}

// a -> b (2), a -> c (3), b c -> g (1), a -> g (10).
// hmax: b 2, c 3, g min(max(2,3)+1, 10) = 4. hadd: g min(2+3+1, 10) = 6. hFF: {o1,o2,o3} = 6.
// LM-cut: cut {o3,o4} (pcf of o3 is c) costs 1; then {o2,o4} costs 3; then {o1,o4} costs 2: 6.
struct StripsTask {
  Task task;
  FactId a, b, c, g;
  OperatorId o1, o2, o3, o4;
  StripsTask() {
    TaskBuilder builder;
    a = builder.add_fact("a");
    b = builder.add_fact("b");
    c = builder.add_fact("c");
    g = builder.add_fact("g");
    o1 = add_operator(builder, "o1", {{pos(a)}, {b}, {}, 2, {}});
    o2 = add_operator(builder, "o2", {{pos(a)}, {c}, {}, 3, {}});
    o3 = add_operator(builder, "o3", {{pos(b), pos(c)}, {g}, {}, 1, {}});
    o4 = add_operator(builder, "o4", {{pos(a)}, {g}, {}, 10, {}});
    builder.set_initial({a});
    builder.set_goal({pos(g)});
    builder.set_action_costs(true);
    task = builder.finish();
  }
};

TEST(HeuristicValues, StripsWithCosts) {
  StripsTask t;
  EXPECT_EQ(eval("max", t.task, {t.a}), 4);
  EXPECT_EQ(eval("add", t.task, {t.a}), 6);
  EXPECT_EQ(eval("ff", t.task, {t.a}), 6);
  EXPECT_EQ(eval("lmcut", t.task, {t.a}), 6);
  EXPECT_EQ(eval("blind", t.task, {t.a}), 1);
  EXPECT_EQ(eval("goalcount", t.task, {t.a}), 1);
  // From {a, b}: hmax = 4 (c is still 3 away), hadd = 4, LM-cut: cut {o3,o4} 1, then {o2,o4} 3 = 4.
  EXPECT_EQ(eval("max", t.task, {t.a, t.b}), 4);
  EXPECT_EQ(eval("add", t.task, {t.a, t.b}), 4);
  EXPECT_EQ(eval("lmcut", t.task, {t.a, t.b}), 4);
}

TEST(HeuristicValues, UnitCostsIgnoreOperatorCosts) {
  StripsTask t;
  // Every operator costs 1: o4 reaches g directly.
  for (const char* name : {"max", "add", "ff", "lmcut", "blind"}) EXPECT_EQ(eval(name, t.task, {t.a}, true), 1) << name;
}

TEST(HeuristicValues, ZeroAtTheGoal) {
  StripsTask t;
  for (const std::string& name : artiplan::search::heuristic_names())
    EXPECT_EQ(eval(name, t.task, {t.a, t.g}), 0) << name;
}

TEST(HeuristicValues, FFPreferredOperatorsAndRelaxedPlanFacts) {
  StripsTask t;
  auto ff = make_heuristic("ff", t.task);
  const std::vector<FactId> state{t.a};
  ASSERT_EQ(ff->evaluate(state), 6);
  const auto preferred = ff->preferred_operators();
  EXPECT_EQ(std::vector<OperatorId>(preferred.begin(), preferred.end()), (std::vector<OperatorId>{t.o1, t.o2}));
  const auto facts = ff->relaxed_plan_facts();
  EXPECT_EQ(std::vector<FactId>(facts.begin(), facts.end()), (std::vector<FactId>{t.b, t.c, t.g}));
  // A second evaluation replaces the first one's plan: from {a, b} only o2 is still needed before o3.
  const std::vector<FactId> later{t.a, t.b};
  ASSERT_EQ(ff->evaluate(later), 4);
  const auto preferred_later = ff->preferred_operators();
  EXPECT_EQ(std::vector<OperatorId>(preferred_later.begin(), preferred_later.end()), (std::vector<OperatorId>{t.o2}));
  const auto facts_later = ff->relaxed_plan_facts();
  EXPECT_EQ(std::vector<FactId>(facts_later.begin(), facts_later.end()), (std::vector<FactId>{t.c, t.g}));
}

// One operator (cost 1): pre p, add q, and (when q) add g. Reaching g needs it twice (h* = 2).
// hmax: q 1, g max(0, 1) + 1 = 2; hadd also 2. hFF's layered plan uses o at level 1 (q) and level 2 (g): 2.
// LM-cut: the first cut is {o} (the effect rule's pcf is q) at cost 1, after which o is free: 1, so the reported
// value is max(hmax, cuts) = 2.
TEST(HeuristicValues, ConditionalEffectNeedingTwoApplications) {
  TaskBuilder builder;
  const FactId p = builder.add_fact("p");
  const FactId q = builder.add_fact("q");
  const FactId g = builder.add_fact("g");
  add_operator(builder, "o", {{pos(p)}, {q}, {}, 1, {{{pos(q)}, {g}, {}}}});
  builder.set_initial({p});
  builder.set_goal({pos(g)});
  const Task task = builder.finish();
  EXPECT_EQ(eval("max", task, {p}), 2);
  EXPECT_EQ(eval("add", task, {p}), 2);
  EXPECT_EQ(eval("ff", task, {p}), 2);
  EXPECT_EQ(eval("lmcut", task, {p}), 2);
  EXPECT_EQ(eval("max", task, {p, q}), 1);
  EXPECT_EQ(eval("lmcut", task, {p, q}), 1);
}

// One operator (cost 5) with two conditional effects, each adding one goal: one application suffices (h* = 5).
// hadd pays the operator per effect (10); hmax, hFF and LM-cut (which reduces the operator's cost once for
// both effects) give 5. Treating the effects as separate operators would make LM-cut 10, over h*.
TEST(HeuristicValues, ConditionalEffectsShareTheirOperatorsCost) {
  TaskBuilder builder;
  const FactId p = builder.add_fact("p");
  const FactId g1 = builder.add_fact("g1");
  const FactId g2 = builder.add_fact("g2");
  add_operator(builder, "o", {{}, {}, {}, 5, {{{pos(p)}, {g1}, {}}, {{pos(p)}, {g2}, {}}}});
  builder.set_initial({p});
  builder.set_goal({pos(g1), pos(g2)});
  builder.set_action_costs(true);
  const Task task = builder.finish();
  EXPECT_EQ(eval("max", task, {p}), 5);
  EXPECT_EQ(eval("add", task, {p}), 10);
  EXPECT_EQ(eval("ff", task, {p}), 5);
  EXPECT_EQ(eval("lmcut", task, {p}), 5);
  EXPECT_EQ(eval("goalcount", task, {p}), 2);
  // Without p no effect can fire: a dead end for every relaxation heuristic.
  for (const char* name : {"max", "add", "ff", "lmcut"}) EXPECT_EQ(eval(name, task, {}), dead) << name;
}

// Preferred operators count an effect's condition: o1 (when q: add g) is in the relaxed plan but its effect
// cannot fire yet; o2 (add q) can.
TEST(HeuristicValues, PreferredOperatorsNeedTheEffectCondition) {
  TaskBuilder builder;
  const FactId p = builder.add_fact("p");
  const FactId q = builder.add_fact("q");
  const FactId g = builder.add_fact("g");
  add_operator(builder, "o1", {{pos(p)}, {}, {}, 1, {{{pos(q)}, {g}, {}}}});
  const OperatorId o2 = add_operator(builder, "o2", {{pos(p)}, {q}, {}, 1, {}});
  builder.set_initial({p});
  builder.set_goal({pos(g)});
  const Task task = builder.finish();
  auto ff = make_heuristic("ff", task);
  const std::vector<FactId> state{p};
  EXPECT_EQ(ff->evaluate(state), 2);
  const auto preferred = ff->preferred_operators();
  EXPECT_EQ(std::vector<OperatorId>(preferred.begin(), preferred.end()), (std::vector<OperatorId>{o2}));
}

// A variable {x0, x1, x2} holding x0; o1: x0 -> x1 (deletes x0); o2: (not x0) -> g. The complementary
// proposition "not x0" is reached only through x1, so every heuristic sees both steps: 2. (Treating negative
// conditions as true would give 1.)
TEST(HeuristicValues, NegativePreconditionOnAMultiValuedVariable) {
  TaskBuilder builder;
  const FactId x0 = builder.add_fact("x0");
  const FactId x1 = builder.add_fact("x1");
  const FactId x2 = builder.add_fact("x2");
  const FactId g = builder.add_fact("g");
  builder.add_variable("x", {x0, x1, x2}, /*has_none_value=*/false);
  add_operator(builder, "o1", {{pos(x0)}, {x1}, {x0}, 1, {}});
  add_operator(builder, "o2", {{neg(x0)}, {g}, {}, 1, {}});
  builder.set_initial({x0});
  builder.set_goal({pos(g)});
  const Task task = builder.finish();
  for (const char* name : {"max", "add", "ff", "lmcut"}) {
    EXPECT_EQ(eval(name, task, {x0}), 2) << name;
    EXPECT_EQ(eval(name, task, {x1}), 1) << name;
    EXPECT_EQ(eval(name, task, {x2}), 1) << name;
  }
}

// A binary fact y: "not y" holds in the variable's none value, reached by an operator that deletes y.
// d: y -> (del y); e: (not y) -> g; f: when (not y) add h.
TEST(HeuristicValues, NegativeConditionsOnABinaryFact) {
  TaskBuilder builder;
  const FactId y = builder.add_fact("y");
  const FactId g = builder.add_fact("g");
  const FactId h = builder.add_fact("h");
  add_operator(builder, "d", {{pos(y)}, {}, {y}, 1, {}});
  add_operator(builder, "e", {{neg(y)}, {g}, {}, 1, {}});
  add_operator(builder, "f", {{}, {}, {}, 1, {{{neg(y)}, {h}, {}}}});
  builder.set_initial({y});
  builder.set_goal({pos(g), pos(h)});
  const Task task = builder.finish();
  // hmax: not-y 1, g 2, h 2 -> 2. hadd: 2 + 2 = 4. hFF: {d, e, f} = 3. LM-cut: {d} 1, then {e}/{f}: 1 + 1 + 1 = 3.
  EXPECT_EQ(eval("max", task, {y}), 2);
  EXPECT_EQ(eval("add", task, {y}), 4);
  EXPECT_EQ(eval("ff", task, {y}), 3);
  EXPECT_EQ(eval("lmcut", task, {y}), 3);
  EXPECT_EQ(eval("lmcut", task, {}), 2);
}

TEST(HeuristicValues, NegativeGoal) {
  TaskBuilder builder;
  const FactId x0 = builder.add_fact("x0");
  const FactId x1 = builder.add_fact("x1");
  builder.add_variable("x", {x0, x1}, /*has_none_value=*/false);
  add_operator(builder, "o", {{pos(x0)}, {x1}, {x0}, 3, {}});
  builder.set_initial({x0});
  builder.set_goal({neg(x0)});
  const Task task = builder.finish();
  for (const char* name : {"max", "add", "ff", "lmcut"}) {
    EXPECT_EQ(eval(name, task, {x0}), 3) << name;
    EXPECT_EQ(eval(name, task, {x1}), 0) << name;
  }
  EXPECT_EQ(eval("goalcount", task, {x0}), 1);
  EXPECT_EQ(eval("blind", task, {x1}), 0);
}

// Axioms as free rules: d <- a, b (layer 0); e <- d (layer 1); goal e. oa: -> a (1); ob: -> b (2).
// hmax 2, hadd 3, hFF 3, LM-cut: {ob} 2 then {oa} 1 = 3.
TEST(HeuristicValues, AxiomsAreFreeRules) {
  TaskBuilder builder;
  const FactId a = builder.add_fact("a");
  const FactId b = builder.add_fact("b");
  const FactId d = builder.add_fact("d", /*derived=*/true);
  const FactId e = builder.add_fact("e", /*derived=*/true);
  add_operator(builder, "oa", {{}, {a}, {}, 1, {}});
  add_operator(builder, "ob", {{}, {b}, {}, 2, {}});
  const std::vector<Literal> body_d{pos(a), pos(b)};
  const std::vector<Literal> body_e{pos(d)};
  builder.add_axiom(d, body_d, 0);
  builder.add_axiom(e, body_e, 1);
  builder.set_initial({});
  builder.set_goal({pos(e)});
  builder.set_action_costs(true);
  const Task task = builder.finish();
  EXPECT_EQ(eval("max", task, {}), 2);
  EXPECT_EQ(eval("add", task, {}), 3);
  EXPECT_EQ(eval("ff", task, {}), 3);
  EXPECT_EQ(eval("lmcut", task, {}), 3);
  EXPECT_EQ(eval("lmcut", task, {a}), 2);
  EXPECT_EQ(eval("max", task, {a, b, d, e}), 0);
}

TEST(HeuristicValues, UnreachableGoalIsADeadEnd) {
  TaskBuilder builder;
  const FactId a = builder.add_fact("a");
  const FactId g = builder.add_fact("g");
  const FactId never = builder.add_fact("never");
  add_operator(builder, "o", {{pos(a), pos(never)}, {g}, {}, 1, {}});
  builder.set_initial({a});
  builder.set_goal({pos(g)});
  const Task task = builder.finish();
  for (const char* name : {"max", "add", "ff", "lmcut"}) EXPECT_EQ(eval(name, task, {a}), dead) << name;
  EXPECT_EQ(eval("blind", task, {a}), 1);  // blind does not look at reachability
  EXPECT_EQ(eval("goalcount", task, {a}), 1);
}

TEST(HeuristicValues, BlindWithoutOperatorsIsADeadEndOutsideTheGoal) {
  TaskBuilder builder;
  const FactId g = builder.add_fact("g");
  builder.set_initial({});
  builder.set_goal({pos(g)});
  const Task task = builder.finish();
  EXPECT_EQ(eval("blind", task, {}), dead);
  EXPECT_EQ(eval("blind", task, {g}), 0);
}

TEST(HeuristicRegistry, NamesAndAdmissibility) {
  StripsTask t;
  const std::vector<std::string> names = artiplan::search::heuristic_names();
  EXPECT_EQ(names, (std::vector<std::string>{"ff", "add", "max", "lmcut", "goalcount", "blind", "scp"}));
  for (const std::string& name : names) {
    auto h = make_heuristic(name, t.task);
    ASSERT_NE(h, nullptr) << name;
    const bool expected = name == "max" || name == "lmcut" || name == "blind" || name == "scp";
    EXPECT_EQ(h->admissible(), expected) << name;
  }
  EXPECT_EQ(make_heuristic("hff", t.task), nullptr);
  EXPECT_EQ(make_heuristic("", t.task), nullptr);
}

}  // namespace
