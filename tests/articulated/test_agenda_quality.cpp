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

class PlanReports final : public search::Observer {
 public:
  void on_plan(const std::vector<task::OperatorId>& /*plan*/, std::int64_t cost) override { costs.push_back(cost); }
  void on_message(const std::string& text) override {
    proven = proven || text.find("proven optimal") != std::string::npos;
  }
  std::vector<std::int64_t> costs;
  bool proven = false;
};

TEST(AgendaQuality, AnytimeReportsEachBetterPlanAndProvesTheLast) {
  GeneratorOptions options;
  options.variant = Variant::authors;
  options.joints = 6;
  options.granularity_deg = 60;
  options.seed = 2;
  options.initial = InitialShape::random;
  const ProblemSpec spec = generate_spec(options);
  const pddl::Problem problem =
      pddl::load_problem_string(encode_problem(Variant::authors, spec), domain(Variant::authors), "<generated>");
  const task::Task task = task::ground(domain(Variant::authors), problem);
  PlanReports reports;
  search::SearchOptions agenda;
  agenda.engine = "agenda";
  agenda.anytime = true;
  agenda.limits.time_seconds = 30;
  agenda.observer = &reports;
  const search::SearchResult result = search::solve(task, agenda);
  ASSERT_EQ(result.status, search::Status::solved) << result.message;
  ASSERT_GE(reports.costs.size(), 2u);  // the agenda's plan, then at least one better one
  for (std::size_t i = 1; i < reports.costs.size(); ++i) EXPECT_LT(reports.costs[i], reports.costs[i - 1]);
  EXPECT_EQ(reports.costs.back(), result.cost);
  search::SearchOptions bfs;
  bfs.engine = "bfs";
  const search::SearchResult optimum = search::solve(task, bfs);
  ASSERT_EQ(optimum.status, search::Status::solved);
  EXPECT_EQ(result.cost, optimum.cost);
  EXPECT_TRUE(reports.proven);
}

}  // namespace
}  // namespace artiplan::articulated
