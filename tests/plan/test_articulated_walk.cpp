// A random walk in the bundled 3-joint conditional model, checked against a direct model of the rotation:
// turning joint j_i by ±90° turns the absolute orientation of links l_i..l_3 (whichever link of j_i the step
// names first, since the problem lists the affected joints for both).

#include <gtest/gtest.h>

#include <random>

#include "plan_test_support.hpp"

namespace artiplan::plan {
namespace {

// Names by appending: g++ 12 warns falsely (-Wrestrict) on "x" + std::to_string(n).
std::string named(const char* prefix, int number) {
  std::string name = prefix;
  name += std::to_string(number);
  return name;
}
std::string angle(int steps) { return named("d", ((steps % 4) + 4) % 4 * 90); }

TEST(ArticulatedWalk, ConditionalModelMatchesTheChainRotation) {
  const testing::LoadedTask task =
      testing::load_task_files(testing::bundled_domain_file("articulated/conditional-domain.pddl"),
                               testing::bundled_domain_file("articulated/conditional-3joints-90.pddl"));
  PlanExecutor executor(task.domain, task.problem);
  ASSERT_TRUE(executor.ok()) << executor.error();
  std::mt19937 random(7);
  std::vector<int> orientation{0, 0, 0};  // of l1..l3, in steps of 90°
  for (int step = 0; step < 200; ++step) {
    const int joint = static_cast<int>(random() % 3);  // j1..j3 between l{joint} and l{joint+1}
    const bool increase = random() % 2 == 0;
    const bool downstream_first = random() % 2 == 0;
    const std::string near = named("l", joint);
    const std::string far = named("l", joint + 1);
    const int delta = increase ? 1 : -1;
    const PlanStep action{increase ? "increase-angle" : "decrease-angle",
                          {downstream_first ? far : near, downstream_first ? near : far, named("j", joint + 1),
                           angle(orientation[joint]), angle(orientation[joint] + delta)},
                          {}};
    ASSERT_TRUE(executor.apply(action).applied()) << action.str();
    for (std::size_t link = static_cast<std::size_t>(joint); link < orientation.size(); ++link) orientation[link] += delta;

    std::vector<std::string> expected;
    for (std::size_t j = 0; j < orientation.size(); ++j)
      expected.push_back("(angle-joint " + angle(orientation[j]) + " " + named("j", static_cast<int>(j) + 1) + ")");
    std::vector<std::string> actual;
    for (const std::string& atom : executor.state().atoms)
      if (atom.rfind("(angle-joint ", 0) == 0) actual.push_back(atom);
    std::sort(expected.begin(), expected.end());
    ASSERT_EQ(actual, expected) << "after step " << step + 1 << " " << action.str();
  }
  EXPECT_EQ(executor.cost(), 200.0);
}

}  // namespace
}  // namespace artiplan::plan
