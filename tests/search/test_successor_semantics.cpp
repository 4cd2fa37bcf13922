// Conditional-effect and axiom semantics of the successor generator, on hand-built tasks.

#include <gtest/gtest.h>

#include "artiplan/search/state_space.hpp"
#include "search_test_support.hpp"

namespace artiplan::search {
namespace {

using task::FactId;
using task::Literal;

std::vector<std::string> names(const task::Task& t, const std::vector<FactId>& facts) {
  std::vector<std::string> out;
  for (FactId f : facts) out.push_back(t.fact(f).name);
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> after(const task::Task& t, task::OperatorId op) {
  StateSpace space(t);
  const auto s = space.initial_state();
  std::vector<task::OperatorId> ops;
  space.applicable_operators(s, ops);
  EXPECT_NE(std::find(ops.begin(), ops.end(), op), ops.end()) << "operator not applicable";
  return names(t, space.true_facts(space.successor(s, op)));
}

TEST(SuccessorSemantics, AtomBothAddedAndDeletedStaysTrue) {
  task::TaskBuilder b;
  const FactId p = b.add_fact("p"), q = b.add_fact("q");
  b.begin_operator("both", {}, 1);
  b.add_effect(p, true);
  b.add_effect(p, false);
  b.add_effect(q, false);
  b.set_initial({q});
  b.set_goal({{p, true}});
  const task::Task t = b.finish();
  EXPECT_EQ(after(t, 0), (std::vector<std::string>{"p"}));
}

TEST(SuccessorSemantics, ConditionalAddBeatsUnconditionalDelete) {
  task::TaskBuilder b;
  const FactId p = b.add_fact("p"), q = b.add_fact("q");
  b.begin_operator("o", {}, 1);
  b.add_effect(p, false);  // delete p ...
  const Literal when_q[] = {{q, true}};
  const FactId add_p[] = {p};
  b.add_conditional_effect(when_q, add_p, {});  // ... but add it back when q: adds win
  b.set_initial({p, q});
  b.set_goal({{p, true}});
  const task::Task t = b.finish();
  EXPECT_EQ(after(t, 0), (std::vector<std::string>{"p", "q"}));
}

TEST(SuccessorSemantics, SeveralEffectsOnOneAtom) {
  task::TaskBuilder b;
  const FactId p = b.add_fact("p"), q = b.add_fact("q"), r = b.add_fact("r");
  b.begin_operator("o", {}, 1);
  const Literal when_q[] = {{q, true}}, when_r[] = {{r, true}}, when_not_q[] = {{q, false}};
  const FactId just_p[] = {p};
  b.add_conditional_effect(when_q, just_p, {});      // fires
  b.add_conditional_effect(when_r, {}, just_p);      // fires too: delete and add of p, so p stays
  b.add_conditional_effect(when_not_q, {}, just_p);  // does not fire
  b.set_initial({q, r});
  b.set_goal({{p, true}});
  const task::Task t = b.finish();
  EXPECT_EQ(after(t, 0), (std::vector<std::string>{"p", "q", "r"}));
}

TEST(SuccessorSemantics, ConditionsReadTheStateBeforeTheAction) {
  task::TaskBuilder b;
  const FactId p = b.add_fact("p"), q = b.add_fact("q"), r = b.add_fact("r"), s = b.add_fact("s");
  b.begin_operator("o", {}, 1);
  b.add_effect(q, true);  // makes q true, but "when q" below must still see q false
  b.add_effect(p, false);
  const Literal when_p[] = {{p, true}}, when_q[] = {{q, true}};
  const FactId add_r[] = {r}, add_s[] = {s};
  b.add_conditional_effect(when_p, add_r, {});  // p held before: fires although o deletes p
  b.add_conditional_effect(when_q, add_s, {});  // q did not hold before: does not fire
  b.set_initial({p});
  b.set_goal({{r, true}});
  const task::Task t = b.finish();
  EXPECT_EQ(after(t, 0), (std::vector<std::string>{"q", "r"}));
}

TEST(SuccessorSemantics, NoConditionalEffectsIsFine) {
  // What a `forall` over an empty set grounds to: an operator with no conditional effect at all.
  task::TaskBuilder b;
  const FactId p = b.add_fact("p");
  b.begin_operator("noop-forall", {}, 1);
  b.set_initial({p});
  b.set_goal({{p, true}});
  const task::Task t = b.finish();
  EXPECT_EQ(after(t, 0), (std::vector<std::string>{"p"}));
}

TEST(SuccessorSemantics, NegativePreconditions) {
  task::TaskBuilder b;
  const FactId p = b.add_fact("p"), q = b.add_fact("q");
  b.begin_operator("needs-not-p", {}, 1);
  b.add_precondition({p, false});
  b.add_effect(q, true);
  b.begin_operator("needs-p", {}, 1);
  b.add_precondition({p, true});
  b.add_effect(q, true);
  b.set_initial({});
  b.set_goal({{q, true}});
  const task::Task t = b.finish();
  StateSpace space(t);
  std::vector<task::OperatorId> ops;
  space.applicable_operators(space.initial_state(), ops);
  EXPECT_EQ(ops, (std::vector<task::OperatorId>{0}));
}

TEST(SuccessorSemantics, MultiValuedVariableShiftedAsAWhole) {
  // Variable x with values x0..x3 and an operator "if x = xi then x := x(i+1 mod 4)": a shift group.
  task::TaskBuilder b;
  std::vector<FactId> x;
  for (int i = 0; i < 4; ++i) x.push_back(b.add_fact("x" + std::to_string(i)));
  const FactId done = b.add_fact("done");
  b.add_variable("x", x, false);
  b.begin_operator("turn", {}, 1);
  b.add_effect(done, true);
  for (int i = 0; i < 4; ++i) {
    const Literal cond[] = {{x[i], true}};
    const FactId add[] = {x[(i + 1) % 4]}, del[] = {x[i]};
    b.add_conditional_effect(cond, add, del);
  }
  b.set_initial({x[3]});
  b.set_goal({{x[1], true}});
  const task::Task t = b.finish();
  StateSpace space(t);
  auto s = space.successor(space.initial_state(), 0);
  EXPECT_EQ(names(t, space.true_facts(s)), (std::vector<std::string>{"done", "x0"}));
  s = space.successor(s, 0);
  EXPECT_EQ(names(t, space.true_facts(s)), (std::vector<std::string>{"done", "x1"}));
  EXPECT_TRUE(space.is_goal(s));
}

TEST(SuccessorSemantics, DerivedFactsRecomputedAfterEachStep) {
  task::TaskBuilder b;
  const FactId p = b.add_fact("p"), q = b.add_fact("q");
  const FactId both = b.add_fact("both", true), neither = b.add_fact("not-both", true);
  b.begin_operator("add-q", {}, 1);
  b.add_effect(q, true);
  b.begin_operator("del-p", {}, 1);
  b.add_effect(p, false);
  const Literal body_both[] = {{p, true}, {q, true}};
  b.add_axiom(both, body_both, 0);
  const Literal body_neither[] = {{both, false}};
  b.add_axiom(neither, body_neither, 1);  // a negation over the lower layer
  b.set_initial({p});
  b.set_goal({{both, true}});
  const task::Task t = b.finish();
  StateSpace space(t);
  const auto s0 = space.initial_state();
  EXPECT_EQ(names(t, space.true_facts(s0)), (std::vector<std::string>{"not-both", "p"}));
  const auto s1 = space.successor(s0, 0);
  EXPECT_EQ(names(t, space.true_facts(s1)), (std::vector<std::string>{"both", "p", "q"}));
  EXPECT_TRUE(space.is_goal(s1));
  const auto s2 = space.successor(s1, 1);  // both must become false again
  EXPECT_EQ(names(t, space.true_facts(s2)), (std::vector<std::string>{"not-both", "q"}));
}

TEST(SuccessorSemantics, RecursiveAxiomsReachAFixpoint) {
  // reach(i) <- reach(i-1) and edge(i-1,i): a chain in one layer.
  task::TaskBuilder b;
  std::vector<FactId> edge, reach;
  for (int i = 0; i < 5; ++i) edge.push_back(b.add_fact("edge" + std::to_string(i)));
  for (int i = 0; i < 5; ++i) reach.push_back(b.add_fact("reach" + std::to_string(i), true));
  const FactId start = b.add_fact("start");
  const Literal base[] = {{start, true}};
  b.add_axiom(reach[0], base, 0);
  for (int i = 4; i >= 1; --i) {  // listed backwards: the fixpoint must not depend on the order
    const Literal body[] = {{reach[i - 1], true}, {edge[i], true}};
    b.add_axiom(reach[i], body, 0);
  }
  b.begin_operator("link3", {}, 1);
  b.add_effect(edge[3], true);
  b.set_initial({start, edge[1], edge[2], edge[4]});
  b.set_goal({{reach[4], true}});
  const task::Task t = b.finish();
  StateSpace space(t);
  const auto s0 = space.initial_state();
  EXPECT_FALSE(space.is_goal(s0));
  EXPECT_TRUE(space.is_goal(space.successor(s0, 0)));
}

}  // namespace
}  // namespace artiplan::search
