// The further encodings of the conditional model (variants.hpp): faithfulness to the kinematic model (every
// applicable grounded action, in the successor generator and in the lifted validator, and along random walks),
// the set of physical rotations each offers, plans of every engine validated, and BFS against a kinematic BFS.

#include <gtest/gtest.h>

#include <deque>
#include <map>
#include <set>

#include "artiplan/articulated/variants.hpp"
#include "artiplan/plan/validator.hpp"
#include "artiplan/search/search.hpp"
#include "artiplan/search/state_space.hpp"
#include "artiplan/task/grounder.hpp"
#include "test_support.hpp"

namespace artiplan::articulated {
namespace {

const pddl::Domain& domain(Variant variant) {
  static const pddl::Domain authors =
      pddl::load_domain(std::string(ARTIPLAN_SOURCE_DIR) + "/domains/" + domain_path(Variant::authors));
  static const pddl::Domain two_sided =
      pddl::load_domain(std::string(ARTIPLAN_SOURCE_DIR) + "/domains/" + domain_path(Variant::two_sided));
  return variant == Variant::authors ? authors : two_sided;
}

struct Instance {
  Variant variant;
  ProblemSpec spec;
  pddl::Problem problem;
};

Instance random_instance(Variant variant, Random& random, std::size_t max_joints = 5) {
  static const int granularities[] = {90, 60, 120, 45, 180};
  Instance instance{variant, {}, {}};
  ProblemSpec& spec = instance.spec;
  spec.joints = 1 + random.below(max_joints);
  spec.granularity_deg = granularities[random.below(5)];
  const int per_turn = 360 / spec.granularity_deg;
  for (std::size_t i = 0; i < spec.joints; ++i) {
    spec.initial_steps.push_back(static_cast<int>(random.below(per_turn)));
    spec.goal_steps.push_back(static_cast<int>(random.below(per_turn)));
  }
  instance.problem = pddl::load_problem_string(encode_problem(variant, spec), domain(variant), "<generated>");
  return instance;
}

std::vector<std::string> fact_names(const task::Task& task, const std::vector<task::FactId>& facts) {
  std::vector<std::string> names;
  for (task::FactId f : facts) names.push_back(task.fact(f).name);
  return names;
}

std::vector<double> degrees_of(const Instance& instance, const std::vector<int>& steps) {
  return testing::degrees(steps, instance.spec.granularity_deg);
}

void check_every_applicable_action(const Instance& instance) {
  const pddl::Domain& dom = domain(instance.variant);
  task::GroundingOptions options;
  options.merge_duplicate_operators = false;
  const task::Task task = task::ground(dom, instance.problem, options);
  search::StateSpace space(task);
  const auto initial = space.initial_state();
  const std::vector<double> before = degrees_of(instance, instance.spec.initial_steps);
  ASSERT_EQ(decode_variant_state(instance.variant, instance.spec, fact_names(task, space.true_facts(initial))), before);

  std::vector<task::OperatorId> applicable;
  space.applicable_operators(initial, applicable);
  plan::PlanExecutor executor(dom, instance.problem);
  ASSERT_TRUE(executor.ok()) << executor.error();
  std::set<std::tuple<std::size_t, Side, int>> rotations;
  for (task::OperatorId op : applicable) {
    const task::OperatorView view = task.op(op);
    const plan::PlanStep call{std::string(view.name), {view.arguments.begin(), view.arguments.end()}, {}};
    const std::string label = task.operator_label(op);
    const SidedRotation rotation = variant_rotation(instance.variant, instance.spec, call);
    EXPECT_TRUE(rotations.insert({rotation.joint, rotation.side, rotation.direction}).second) << "twice: " << label;
    const std::vector<double> expected = apply_rotation(before, rotation);

    const auto successor = space.successor(initial, op);
    EXPECT_EQ(decode_variant_state(instance.variant, instance.spec, fact_names(task, space.true_facts(successor))),
              expected)
        << "successor generator, " << label;
    executor.reset();
    const auto outcome = executor.apply(call);
    ASSERT_TRUE(outcome.applied()) << label << ": " << outcome.reason;
    EXPECT_EQ(decode_variant_state(instance.variant, instance.spec, executor.state().atoms), expected)
        << "validator, " << label;
  }
  // Both directions of: every joint's downstream side, and the upstream side of every joint but j1 (whose
  // upstream side is the fixed ground link).
  const std::size_t n = instance.spec.joints;
  EXPECT_EQ(applicable.size(), 2 * n + 2 * (n - 1));
  for (std::size_t j = 1; j <= n; ++j)
    for (int d : {-1, 1}) {
      EXPECT_TRUE(rotations.count({j, Side::downstream, d})) << "downstream j" << j;
      const std::size_t upstream = instance.variant == Variant::authors ? j + 1 : j;  // authors: l1..l_j turn
      if (j > 1) {
        EXPECT_TRUE(rotations.count({upstream, Side::upstream, d})) << "upstream at j" << j;
      }
    }
}

class VariantTest : public ::testing::TestWithParam<Variant> {};

TEST_P(VariantTest, EveryApplicableActionIsItsPhysicalRotation) {
  Random random(GetParam() == Variant::authors ? 404 : 505);
  for (int trial = 0; trial < 25; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    check_every_applicable_action(random_instance(GetParam(), random));
  }
}

TEST_P(VariantTest, RandomWalksStayFaithful) {
  Random random(GetParam() == Variant::authors ? 606 : 707);
  for (int trial = 0; trial < 6; ++trial) {
    const Instance instance = random_instance(GetParam(), random);
    const task::Task task = task::ground(domain(GetParam()), instance.problem);
    search::StateSpace space(task);
    auto state = space.initial_state();
    std::vector<double> configuration = degrees_of(instance, instance.spec.initial_steps);
    plan::PlanExecutor executor(domain(GetParam()), instance.problem);
    std::vector<task::OperatorId> applicable;
    for (int step = 0; step < 30; ++step) {
      space.applicable_operators(state, applicable);
      ASSERT_FALSE(applicable.empty());
      const task::OperatorId op = applicable[random.below(applicable.size())];
      const task::OperatorView view = task.op(op);
      const plan::PlanStep call{std::string(view.name), {view.arguments.begin(), view.arguments.end()}, {}};
      configuration = apply_rotation(configuration, variant_rotation(GetParam(), instance.spec, call));
      state = space.successor(state, op);
      ASSERT_TRUE(executor.apply(call).applied());
      ASSERT_EQ(decode_variant_state(GetParam(), instance.spec, fact_names(task, space.true_facts(state))),
                configuration)
          << "step " << step;
      ASSERT_EQ(decode_variant_state(GetParam(), instance.spec, executor.state().atoms), configuration);
    }
  }
}

// The shortest number of physical rotations, by breadth-first search over configurations (no PDDL involved).
std::size_t kinematic_optimum(const Instance& instance) {
  const std::size_t n = instance.spec.joints;
  const double delta = instance.spec.granularity_deg;
  std::vector<SidedRotation> moves;
  for (std::size_t j = 1; j <= n; ++j)
    for (int d : {-1, 1}) {
      moves.push_back({j, Side::downstream, d, delta});
      if (j > 1) moves.push_back({instance.variant == Variant::authors ? j + 1 : j, Side::upstream, d, delta});
    }
  const std::vector<double> goal = degrees_of(instance, instance.spec.goal_steps);
  std::map<std::vector<double>, std::size_t> depth{{degrees_of(instance, instance.spec.initial_steps), 0}};
  std::deque<std::vector<double>> queue{depth.begin()->first};
  while (!queue.empty()) {
    const std::vector<double> c = queue.front();
    queue.pop_front();
    if (c == goal) return depth[c];
    for (const SidedRotation& m : moves) {
      std::vector<double> next = apply_rotation(c, m);
      if (depth.emplace(next, depth[c] + 1).second) queue.push_back(std::move(next));
    }
  }
  return static_cast<std::size_t>(-1);
}

TEST_P(VariantTest, EveryEnginesPlansAreValidAndBreadthFirstIsOptimal) {
  Random random(GetParam() == Variant::authors ? 808 : 909);
  for (int trial = 0; trial < 3; ++trial) {
    const Instance instance = random_instance(GetParam(), random, 4);
    SCOPED_TRACE(std::to_string(instance.spec.joints) + " joints at " + std::to_string(instance.spec.granularity_deg));
    const std::size_t optimum = kinematic_optimum(instance);
    const task::Task task = task::ground(domain(GetParam()), instance.problem);
    for (const search::EngineInfo& engine : search::engines()) {
      SCOPED_TRACE(engine.name);
      search::SearchOptions options;
      options.engine = engine.name;
      options.limits.time_seconds = 20;
      const search::SearchResult result = search::solve(task, options);
      const bool incomplete = engine.description.find("incomplete") != std::string::npos;
      if (incomplete && result.status != search::Status::solved) continue;
      ASSERT_EQ(result.status, search::Status::solved) << result.message;
      plan::Plan plan;
      std::vector<double> configuration = degrees_of(instance, instance.spec.initial_steps);
      for (task::OperatorId op : result.plan) {
        const task::OperatorView view = task.op(op);
        const plan::PlanStep call{std::string(view.name), {view.arguments.begin(), view.arguments.end()}, {}};
        plan.push_back(call);
        configuration = apply_rotation(configuration, variant_rotation(GetParam(), instance.spec, call));
      }
      const plan::ValidationResult validation = plan::validate(domain(GetParam()), instance.problem, plan);
      EXPECT_TRUE(validation.valid) << validation.summary();
      EXPECT_EQ(configuration, degrees_of(instance, instance.spec.goal_steps));
      EXPECT_GE(result.plan.size(), optimum);
      if (engine.optimal) {
        EXPECT_EQ(result.plan.size(), optimum);
      }
    }
  }
}

TEST(Variants, GeneratorWritesTheAuthorsEncoding) {
  GeneratorOptions options;
  options.variant = Variant::authors;
  options.joints = 4;
  options.granularity_deg = 45;
  options.seed = 3;
  const std::string text = generate_problem(options);
  EXPECT_NE(text.find("(:domain ArticulatedObject)"), std::string::npos);
  EXPECT_NE(text.find("(Fixed Link_0)"), std::string::npos);
  EXPECT_NE(text.find("(Affected Joint_4 Link_1 Joint_1)"), std::string::npos);  // downstream
  EXPECT_NE(text.find("(Affected Joint_1 Link_3 Joint_4)"), std::string::npos);  // upstream
  std::size_t affected = 0;
  for (std::size_t at = text.find("(Affected "); at != std::string::npos; at = text.find("(Affected ", at + 1))
    ++affected;
  EXPECT_EQ(affected, 4u * 3u);  // L·(L−1)
  const pddl::Problem problem = pddl::load_problem_string(text, domain(Variant::authors), "<generated>");
  EXPECT_EQ(problem.name, "articulated-authors-4j-45deg-s3");
}

TEST(Variants, ReadingRejectsWhatIsNotARotation) {
  ProblemSpec spec;
  spec.joints = 3;
  spec.granularity_deg = 90;
  EXPECT_THROW(
      variant_rotation(Variant::authors, spec, {"IncreaseAngle", {"Link_0", "Link_1", "Joint_1", "a", "b"}, {}}),
      std::invalid_argument);  // the ground link is fixed
  EXPECT_THROW(variant_rotation(Variant::two_sided, spec, {"turn-ccw", {"l3", "j1"}, {}}), std::invalid_argument);
  EXPECT_THROW(variant_rotation(Variant::two_sided, spec, {"increase-angle", {"l1", "j1"}, {}}), std::invalid_argument);
  EXPECT_THROW(decode_variant_state(Variant::two_sided, spec, {"(angle-joint d0 j1)", "(angle-joint d90 j2)"}),
               std::invalid_argument);  // j3 has no orientation
}

// In the authors' encoding the goal agenda finds the base-to-tip order from the operators' effects (no upstream
// rotation leaves the other goals alone), so its plans are never longer than the downstream-only optimum.
TEST(Variants, AgendaFollowsTheChainInTheAuthorsEncoding) {
  for (std::uint64_t seed : {1, 2, 3}) {
    GeneratorOptions options;
    options.variant = Variant::authors;
    options.joints = 10;
    options.granularity_deg = 45;
    options.seed = seed;
    options.initial = InitialShape::random;
    const ProblemSpec spec = generate_spec(options);
    const pddl::Problem problem =
        pddl::load_problem_string(encode_problem(Variant::authors, spec), domain(Variant::authors), "<generated>");
    const task::Task task = task::ground(domain(Variant::authors), problem);
    search::SearchOptions search_options;
    search_options.engine = "agenda";
    search_options.limits.time_seconds = 20;
    const search::SearchResult result = search::solve(task, search_options);
    ASSERT_EQ(result.status, search::Status::solved) << result.message;
    plan::Plan plan;
    for (task::OperatorId op : result.plan) {
      const task::OperatorView view = task.op(op);
      plan.push_back(plan::PlanStep{std::string(view.name), {view.arguments.begin(), view.arguments.end()}, {}});
    }
    EXPECT_TRUE(plan::validate(domain(Variant::authors), problem, plan).valid);
    const std::size_t downstream_only =
        optimal_plan_length(testing::degrees(spec.initial_steps, 45), testing::degrees(spec.goal_steps, 45), 45);
    EXPECT_LE(result.plan.size(), downstream_only) << "seed " << seed;
  }
}

INSTANTIATE_TEST_SUITE_P(Encodings, VariantTest, ::testing::Values(Variant::authors, Variant::two_sided),
                         [](const auto& info) {
                           return std::string(info.param == Variant::authors ? "Authors" : "TwoSided");
                         });

}  // namespace
}  // namespace artiplan::articulated
