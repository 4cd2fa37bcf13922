// The encoders of both models, read back by the decoder.

#include <gtest/gtest.h>

#include <algorithm>

#include "artiplan/articulated/decoding.hpp"
#include "test_support.hpp"

namespace artiplan::articulated {
namespace {

using testing::degrees;
using testing::parse;

std::size_t count_facts(const pddl::Problem& problem, const std::string& predicate) {
  return static_cast<std::size_t>(std::count_if(problem.init.begin(), problem.init.end(),
                                                [&](const pddl::Atom& a) { return a.predicate == predicate; }));
}

bool has_fact(const pddl::Problem& problem, const std::string& text) {
  return std::any_of(problem.init.begin(), problem.init.end(), [&](const pddl::Atom& a) {
    std::string s = "(" + a.predicate;
    for (const auto& t : a.arguments) s += " " + t.name;
    return s + ")" == text;
  });
}

ProblemSpec spec_of(std::vector<int> initial, std::vector<int> goal, int delta) {
  ProblemSpec spec;
  spec.joints = initial.size();
  spec.granularity_deg = delta;
  spec.initial_steps = std::move(initial);
  spec.goal_steps = std::move(goal);
  return spec;
}

TEST(Encoding, BasicModelStoresRelativeAngles) {
  // Absolute 90, 90, 0 -> relative 90, 0, 270.
  const auto problem = parse(Model::basic, encode_problem(Model::basic, spec_of({0, 0, 0}, {1, 1, 0}, 90)));
  EXPECT_EQ(problem.domain_name, "articulated-basic");
  EXPECT_EQ(count_facts(problem, "connected"), 6u);
  EXPECT_EQ(count_facts(problem, "angle-before"), 4u);
  EXPECT_TRUE(has_fact(problem, "(angle-before d270 d0)"));
  EXPECT_EQ(count_facts(problem, "affected"), 0u);
  const DecodedProblem decoded = decode_problem(testing::domain(Model::basic), problem);
  EXPECT_EQ(decoded.model, Model::basic);
  EXPECT_EQ(decoded.goal_absolute, (std::vector<double>{90, 90, 0}));
  ASSERT_EQ(problem.goal.children.size(), 3u);
  EXPECT_EQ(problem.goal.children[1].atom.arguments[0].name, "d0");
  EXPECT_EQ(problem.goal.children[2].atom.arguments[0].name, "d270");
}

TEST(Encoding, ConditionalModelStoresAbsoluteOrientationsAndBothOrderingsOfAffected) {
  const auto problem = parse(Model::conditional, encode_problem(Model::conditional, spec_of({0, 0, 0}, {1, 1, 0}, 90)));
  EXPECT_EQ(problem.goal.children[1].atom.arguments[0].name, "d90");
  EXPECT_EQ(count_facts(problem, "affected"), 6u);  // n(n-1)
  for (const char* fact : {"(affected j2 l0 j1)", "(affected j2 l1 j1)", "(affected j3 l0 j1)", "(affected j3 l1 j1)",
                           "(affected j3 l1 j2)", "(affected j3 l2 j2)"})
    EXPECT_TRUE(has_fact(problem, fact)) << fact;
  const auto large = parse(Model::conditional, generate_problem({Model::conditional, 40, 30, 5}));
  EXPECT_EQ(count_facts(large, "affected"), 40u * 39u);
}

TEST(Encoding, MatchesTheHandWrittenExamplesOfTheRepository) {
  for (Model model : {Model::basic, Model::conditional}) {
    const std::string name = std::string(to_string(model)) + "-3joints-90.pddl";
    const pddl::Problem bundled =
        pddl::load_problem(std::string(ARTIPLAN_SOURCE_DIR) + "/domains/articulated/" + name, testing::domain(model));
    const DecodedProblem decoded = decode_problem(testing::domain(model), bundled);
    ProblemSpec spec = spec_of({0, 0, 0}, {}, 90);
    for (double g : decoded.goal_absolute) spec.goal_steps.push_back(static_cast<int>(g / 90));
    const pddl::Problem encoded = parse(model, encode_problem(model, spec));
    // Same facts, whatever their order.
    auto sorted = [](std::vector<pddl::Atom> atoms) {
      std::sort(atoms.begin(), atoms.end(), [](const pddl::Atom& a, const pddl::Atom& b) {
        std::string x = a.predicate, y = b.predicate;
        for (const auto& t : a.arguments) x += " " + t.name;
        for (const auto& t : b.arguments) y += " " + t.name;
        return x < y;
      });
      return atoms;
    };
    EXPECT_EQ(sorted(encoded.init), sorted(bundled.init)) << name;
    EXPECT_EQ(encoded.goal, bundled.goal) << name;
    EXPECT_EQ(optimal_plan_length(decoded.initial_absolute, decoded.goal_absolute, 90), 2u);
  }
}

TEST(Encoding, RoundTripThroughTheDecoderOnRandomProblems) {
  Random random(2017);
  for (int trial = 0; trial < 60; ++trial) {
    const Model model = trial % 2 ? Model::basic : Model::conditional;
    const int delta = std::vector<int>{90, 60, 45, 30, 120, 180}[random.below(6)];
    const std::size_t n = 1 + random.below(12);
    ProblemSpec spec;
    spec.joints = n;
    spec.granularity_deg = delta;
    for (std::size_t i = 0; i < n; ++i) {
      // Unnormalised values too: the encoder wraps them.
      spec.initial_steps.push_back(static_cast<int>(random.below(3 * 360 / delta)) - 360 / delta);
      spec.goal_steps.push_back(static_cast<int>(random.below(360 / delta)));
    }
    const DecodedProblem decoded = decode_problem(testing::domain(model), parse(model, encode_problem(model, spec)));
    EXPECT_EQ(decoded.model, model);
    EXPECT_EQ(decoded.granularity_deg, delta);
    EXPECT_EQ(decoded.joints, n);
    std::vector<double> initial;
    for (int s : spec.initial_steps) initial.push_back(normalize_degrees(static_cast<double>(s) * delta));
    EXPECT_EQ(decoded.initial_absolute, initial);
    EXPECT_EQ(decoded.goal_absolute, degrees(spec.goal_steps, delta));
    EXPECT_EQ(decoded.link_names.front(), "l0");
    EXPECT_EQ(decoded.joint_names.back(), "j" + std::to_string(n));
  }
}

TEST(Encoding, RejectsInconsistentSpecs) {
  EXPECT_THROW(encode_problem(Model::basic, spec_of({0, 0}, {0}, 90)), std::invalid_argument);
  EXPECT_THROW(encode_problem(Model::basic, spec_of({0}, {0}, 7)), std::invalid_argument);
  EXPECT_THROW(encode_problem(Model::basic, spec_of({0}, {0}, 360)), std::invalid_argument);
  EXPECT_THROW(encode_problem(Model::basic, spec_of({}, {}, 90)), std::invalid_argument);
  ProblemSpec bad_name = spec_of({0}, {0}, 90);
  bad_name.name = "two words";
  EXPECT_THROW(encode_problem(Model::basic, bad_name), std::invalid_argument);
}

TEST(Encoding, DomainPaths) {
  EXPECT_EQ(domain_path(Model::basic), "articulated/basic-domain.pddl");
  EXPECT_EQ(domain_path(Model::conditional), "articulated/conditional-domain.pddl");
  EXPECT_STREQ(to_string(Model::conditional), "conditional");
}

}  // namespace
}  // namespace artiplan::articulated
