// The goal agenda's plans on the encodings where rotating the upstream side of a joint moves the joints on the
// base side (the authors' and the two-sided one): as short as breadth-first search's, on tasks too big to be
// searched whole by the agenda (so its stage-by-stage plan is improved afterwards), and valid for the lifted
// validator.

#include <gtest/gtest.h>

#include "artiplan/articulated/variants.hpp"
#include "artiplan/plan/validator.hpp"
#include "artiplan/search/search.hpp"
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

class Messages final : public search::Observer {
 public:
  void on_message(const std::string& text) override { improved = improved || text.starts_with("plan improvement"); }
  bool improved = false;
};

struct Case {
  Variant variant;
  std::uint64_t seed;
};

TEST(AgendaQuality, AsShortAsBreadthFirstSearchWhereUpstreamRotationsHelp) {
  // 6 links at 60°: 6^6 states, above what the agenda searches whole; these seeds' stage-by-stage plans are
  // longer than the optimum.
  bool any_improved = false;
  for (const Case c : {Case{Variant::authors, 2}, Case{Variant::authors, 3}, Case{Variant::two_sided, 2}}) {
    GeneratorOptions options;
    options.variant = c.variant;
    options.joints = 6;
    options.granularity_deg = 60;
    options.seed = c.seed;
    options.initial = InitialShape::random;
    const ProblemSpec spec = generate_spec(options);
    const pddl::Problem problem =
        pddl::load_problem_string(encode_problem(c.variant, spec), domain(c.variant), "<generated>");
    const task::Task task = task::ground(domain(c.variant), problem);
    Messages messages;
    search::SearchOptions agenda;
    agenda.engine = "agenda";
    agenda.limits.time_seconds = 20;
    agenda.observer = &messages;
    const search::SearchResult result = search::solve(task, agenda);
    ASSERT_EQ(result.status, search::Status::solved) << result.message;
    search::SearchOptions bfs;
    bfs.engine = "bfs";
    bfs.limits.time_seconds = 20;
    const search::SearchResult optimum = search::solve(task, bfs);
    ASSERT_EQ(optimum.status, search::Status::solved) << optimum.message;
    EXPECT_EQ(result.plan.size(), optimum.plan.size()) << "seed " << c.seed;
    any_improved = any_improved || messages.improved;
    plan::Plan plan;
    for (task::OperatorId op : result.plan) {
      const task::OperatorView view = task.op(op);
      plan.push_back(plan::PlanStep{std::string(view.name), {view.arguments.begin(), view.arguments.end()}, {}});
    }
    const plan::ValidationResult validation = plan::validate(domain(c.variant), problem, plan);
    EXPECT_TRUE(validation.valid) << validation.summary();
  }
  EXPECT_TRUE(any_improved);  // the improvement pass, not the stages alone, made these plans optimal
}

}  // namespace
}  // namespace artiplan::articulated
