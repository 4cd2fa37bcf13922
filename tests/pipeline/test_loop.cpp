// End to end: rendered scenes → perception → plan → validation → targets → simulated execution → replanning.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "artiplan/articulated/object_file.hpp"
#include "artiplan/perception/camera.hpp"
#include "artiplan/perception/errors.hpp"
#include "artiplan/perception/render.hpp"
#include "artiplan/pipeline/collision.hpp"
#include "artiplan/pipeline/executor.hpp"
#include "artiplan/pipeline/loop.hpp"
#include "artiplan/pipeline/storyboard.hpp"
#include "artiplan/robot/scene.hpp"
#include "artiplan/robot/urdf.hpp"

namespace artiplan::pipeline {
namespace {

LoopConfig three_link_config(articulated::Model model) {
  LoopConfig config;
  config.object =
      articulated::load_object_description(std::string(ARTIPLAN_SOURCE_DIR) + "/tests/data/pipeline/three_links.json");
  config.camera =
      perception::load_camera_description(std::string(ARTIPLAN_SOURCE_DIR) + "/tests/data/pipeline/camera_wide.json");
  config.perception.model = model;
  config.perception.granularity_deg = 90;
  config.scene.table.x = 0.5;  // the object close in front of the robot, well inside both arms' reach
  config.arms = robot::make_arms(robot::RobotModel::from_file(std::string(ARTIPLAN_SOURCE_DIR) + "/robots/baxter.urdf"),
                                 config.scene);
  config.domains_directory = std::string(ARTIPLAN_SOURCE_DIR) + "/domains";
  config.search.limits.time_seconds = 20;
  return config;
}

TEST(Loop, ReachesTheGoalWithoutReplanningWhenNothingDisturbs) {
  for (articulated::Model model : {articulated::Model::basic, articulated::Model::conditional}) {
    LoopConfig config = three_link_config(model);
    config.goal_steps = {1, 0, 3};  // 90, 0, 270
    SimulatedExecutor executor(config.object, config.camera, {0, 90, 180});
    const LoopResult result = run_loop(config, executor);
    EXPECT_TRUE(result.goal_reached) << result.reason;
    EXPECT_EQ(result.replans, 0U);
    ASSERT_EQ(result.plans.size(), 1U);
    EXPECT_EQ(result.plans[0].steps.size(), result.plans[0].optimal_length);
    EXPECT_EQ(result.initial_steps, (std::vector<int>{0, 1, 2}));
    EXPECT_EQ(result.final_steps, config.goal_steps);
    for (const LogEntry& e : result.log) EXPECT_TRUE(e.agrees);
    // The world really is at the goal.
    const std::vector<int> world = to_steps(executor.world(), 90);
    EXPECT_EQ(world, config.goal_steps);
    EXPECT_TRUE(result.plans[0].targets.feasible());
  }
}

TEST(Loop, NoticesADisturbanceReplansAndReachesTheGoal) {
  LoopConfig config = three_link_config(articulated::Model::conditional);
  config.goal_steps = {1, 0, 3};  // 90, 0, 270
  SimulatorOptions simulator;
  simulator.disturbances.push_back({1, 3, -90});  // after the first step, l3 is knocked back by 90°
  SimulatedExecutor executor(config.object, config.camera, {0, 90, 180}, simulator);
  const LoopResult result = run_loop(config, executor);
  EXPECT_TRUE(result.goal_reached) << result.reason;
  EXPECT_GE(result.replans, 1U);
  ASSERT_GE(result.plans.size(), 2U);
  ASSERT_FALSE(result.log.empty());
  EXPECT_FALSE(result.log[0].agrees);
  EXPECT_TRUE(result.log[0].replanned);
  EXPECT_EQ(result.plans[1].from_steps, result.log[0].perceived_steps);
  EXPECT_EQ(to_steps(executor.world(), 90), config.goal_steps);
}

// Hides a held link's tag in the first image after a step, as a gripper does, then shows the scene again.
class OccludingExecutor : public Executor {
 public:
  OccludingExecutor(SimulatedExecutor& inner, const articulated::ObjectDescription& object,
                    const perception::CameraDescription& camera, std::size_t hidden_link)
      : inner_(inner), object_(object), camera_(camera), hidden_link_(hidden_link) {}
  void execute(const articulated::DecodedStep& step, std::size_t number) override {
    inner_.execute(step, number);
    hide_next_ = number == 1;  // the gripper still holds the link when the camera looks after step 1
    held_.clear();
    if (hide_next_) held_.push_back(hidden_link_);
  }
  cv::Mat capture() override {
    if (!hide_next_) {
      held_.clear();
      return inner_.capture();
    }
    hide_next_ = false;
    perception::Scene scene = perception::make_scene(object_, inner_.world(), camera_);
    const int hidden_id = object_.tags[hidden_link_ - 1].tag_id;
    std::erase_if(scene.tags, [hidden_id](const perception::SceneTag& t) { return t.id == hidden_id; });
    return perception::render_scene(scene, camera_, {});
  }
  [[nodiscard]] std::vector<std::size_t> held_links() const override { return held_; }

 private:
  SimulatedExecutor& inner_;
  articulated::ObjectDescription object_;
  perception::CameraDescription camera_;
  std::size_t hidden_link_;
  bool hide_next_ = false;
  std::vector<std::size_t> held_;
};

TEST(Loop, LooksAgainWhenAHeldLinksTagIsHidden) {
  LoopConfig config = three_link_config(articulated::Model::conditional);
  config.goal_steps = {1, 0, 3};
  SimulatedExecutor simulated(config.object, config.camera, {0, 90, 180});
  OccludingExecutor executor(simulated, config.object, config.camera, 2);
  const LoopResult result = run_loop(config, executor);
  EXPECT_TRUE(result.goal_reached) << result.reason;
  EXPECT_EQ(result.looked_again, 1U);
  EXPECT_EQ(result.replans, 0U);

  // Without another look allowed, the occlusion ends the run as the perception error it is, naming the link.
  config.look_again = 0;
  SimulatedExecutor again(config.object, config.camera, {0, 90, 180});
  OccludingExecutor strict(again, config.object, config.camera, 2);
  try {
    run_loop(config, strict);
    ADD_FAILURE() << "expected an occlusion";
  } catch (const perception::PerceptionError& e) {
    EXPECT_TRUE(e.only_occlusion()) << e.what();
    EXPECT_EQ(e.occluded_links(), (std::vector<std::size_t>{2}));
  }
}

TEST(Loop, GivesUpAfterTheReplanBudget) {
  LoopConfig config = three_link_config(articulated::Model::conditional);
  config.goal_steps = {1, 0, 3};
  config.max_replans = 0;
  SimulatorOptions simulator;
  simulator.disturbances.push_back({1, 3, -90});
  SimulatedExecutor executor(config.object, config.camera, {0, 90, 180}, simulator);
  const LoopResult result = run_loop(config, executor);
  EXPECT_FALSE(result.goal_reached);
  EXPECT_NE(result.reason.find("replans"), std::string::npos) << result.reason;
}

TEST(Loop, AnImageWithoutTagsIsAPerceptionError) {
  LoopConfig config = three_link_config(articulated::Model::conditional);
  config.goal_steps = {1, 0, 3};
  SimulatorOptions simulator;
  simulator.first_image = cv::Mat(config.camera.height, config.camera.width, CV_8UC1, cv::Scalar(128));
  SimulatedExecutor executor(config.object, config.camera, {0, 0, 0}, simulator);
  EXPECT_THROW(run_loop(config, executor), perception::PerceptionError);
}

TEST(Loop, AnObjectOutOfTheArmsReachIsReportedAsUnreachable) {
  LoopConfig config = three_link_config(articulated::Model::conditional);
  config.goal_steps = {1, 0, 3};
  config.scene.table.x = 3.0;  // the table three metres away
  config.arms = robot::make_arms(robot::RobotModel::from_file(std::string(ARTIPLAN_SOURCE_DIR) + "/robots/baxter.urdf"),
                                 config.scene);
  SimulatedExecutor executor(config.object, config.camera, {0, 90, 180});
  try {
    run_loop(config, executor);
    FAIL() << "expected LoopError";
  } catch (const LoopError& e) {
    EXPECT_EQ(e.kind(), LoopError::Kind::unreachable);
    EXPECT_NE(std::string(e.what()).find("step 1"), std::string::npos) << e.what();
  }
}

TEST(Loop, AGoalOfTheWrongSizeIsBadInput) {
  LoopConfig config = three_link_config(articulated::Model::basic);
  config.goal_steps = {1, 1};
  SimulatedExecutor executor(config.object, config.camera, {0, 90, 180});
  try {
    run_loop(config, executor);
    FAIL() << "expected LoopError";
  } catch (const LoopError& e) {
    EXPECT_EQ(e.kind(), LoopError::Kind::bad_input);
  }
}

TEST(Collision, CrossingAndFoldedLinksCollideAStraightChainDoesNot) {
  articulated::ArticulatedObject object;
  object.link_lengths = {0.2, 0.2, 0.2, 0.2};
  EXPECT_FALSE(self_colliding(object, {0, 0, 0, 0}));
  EXPECT_FALSE(self_colliding(object, {0, 90, 180, 180}, 0.02));  // a U: l1 and l3 are 0.2 apart
  EXPECT_TRUE(self_colliding(object, {0, 180, 0, 0}));            // l2 folded back onto l1
  EXPECT_TRUE(self_colliding(object, {0, 90, 180, 270}, 0.02));   // a closed square: l4 ends on j1
  EXPECT_TRUE(self_colliding(object, {0, 120, 240, 0}, 0.02));    // l3 crosses l1 region
}

TEST(Storyboard, DrawsOnePanelPerStepAndTheEnd) {
  const articulated::ObjectDescription object =
      articulated::load_object_description(std::string(ARTIPLAN_SOURCE_DIR) + "/tests/data/pipeline/three_links.json");
  std::vector<articulated::DecodedStep> steps(2);
  steps[0].rotation = {2, +1, 90};
  steps[0].absolute_after = {0, 90, 90};
  steps[1].rotation = {3, -1, 90};
  steps[1].absolute_after = {0, 90, 0};
  const auto panels = plan_panels({0, 0, 0}, steps);
  ASSERT_EQ(panels.size(), 3U);
  EXPECT_EQ(panels[0].joint, 2U);
  EXPECT_EQ(panels[1].absolute_deg, (std::vector<double>{0, 90, 90}));
  const std::string svg = storyboard_svg(object.object, panels, {0, 90, 0}, "test");
  EXPECT_EQ(svg.rfind("<svg", 0), 0U);
  EXPECT_NE(svg.find("step 2: j3 -90"), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
}

}  // namespace
}  // namespace artiplan::pipeline
