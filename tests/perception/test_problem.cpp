#include <gtest/gtest.h>

#include "artiplan/perception/problem.hpp"
#include "artiplan/perception/render.hpp"
#include "fixtures.hpp"

namespace artiplan::perception {
namespace {

Perception perceived(articulated::Model model) {
  const auto object = testing::three_links();
  const auto camera = testing::small_camera();
  PerceptionOptions options;
  options.granularity_deg = 90;
  options.model = model;
  return perceive(render_scene(make_scene(object, {0, 90, 180}), camera, testing::quick_render()), object, camera,
                  options);
}

TEST(PerceivedProblem, EncodesThePerceivedStateInEitherModel) {
  for (articulated::Model model : {articulated::Model::basic, articulated::Model::conditional}) {
    const Perception p = perceived(model);
    const std::vector<int> goal{0, 0, 0};
    const articulated::ProblemSpec spec = problem_spec(p, goal, "scene");
    EXPECT_EQ(spec.joints, 3u);
    EXPECT_EQ(spec.initial_steps, (std::vector<int>{0, 1, 2}));
    EXPECT_EQ(spec.goal_steps, goal);
    EXPECT_NE(spec.header_comment.find("abs_deg"), std::string::npos);
    const std::string text = perceived_problem(p, goal, "scene");
    EXPECT_EQ(text, articulated::encode_problem(model, spec));
    EXPECT_NE(text.find("(define (problem scene)"), std::string::npos) << text.substr(0, 400);
  }
}

TEST(PerceivedProblem, GoalAnglesMustBeMultiplesOfTheGranularity) {
  EXPECT_EQ(goal_steps_from_angles({0, 90, 270}, 3, 90), (std::vector<int>{0, 1, 3}));
  EXPECT_EQ(goal_steps_from_angles({-90, 360, 450}, 3, 90), (std::vector<int>{3, 0, 1}));
  try {
    goal_steps_from_angles({0, 45, 90}, 3, 90);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("link l2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(goal_steps_from_angles({0, 90}, 3, 90), std::invalid_argument);
}

}  // namespace
}  // namespace artiplan::perception
