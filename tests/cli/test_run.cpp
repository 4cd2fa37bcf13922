// plan-solve run, end to end on a rendered 3-link scene: the files it writes, its summary, and for each kind of
// bad input the documented exit code with nothing left in the output directory that looks like a success.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "run_command.hpp"
#ifdef ARTIPLAN_HAVE_ROBOT
#include "../robot/independent_check.hpp"
#endif

#ifdef ARTIPLAN_HAVE_PIPELINE

namespace {

using artiplan::testing::run_plan_solve;
using artiplan::testing::slurp;
namespace fs = std::filesystem;

const std::string kPipelineData = std::string(ARTIPLAN_TEST_DATA_DIR) + "/pipeline/";
const std::string kPipelineObject = "--object '" + kPipelineData + "three_links.json'";
const std::string kCamera = "--camera '" + kPipelineData + "camera_wide.json'";

class RunCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("artiplan-run-cli-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  std::string render(const std::string& angles, const std::string& camera = kCamera) {
    const auto r = run_plan_solve("render " + kPipelineObject + " " + camera + " --angles " + angles +
                                  " --noise 2 --seed 5 -o '" + path("start.png") + "'");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return path("start.png");
  }
  artiplan::testing::CommandResult run(const std::string& image, const std::string& extra,
                                       const std::string& scene = "scene_near.json") {
    return run_plan_solve("run --image '" + image + "' " + kPipelineObject + " " + kCamera + " --scene '" +
                          kPipelineData + scene + "' --model conditional --granularity 90 --out '" + path("out") +
                          "' " + extra);
  }
  /// A failed run leaves at most FAILED.txt with the reason: no plan, targets, log, storyboard or summary.
  void expect_no_success_files() const {
    for (const char* name : {"plan.txt", "targets.json", "log.jsonl", "storyboard.svg", "summary.json", ".partial"})
      EXPECT_FALSE(fs::exists(dir_ / "out" / name)) << name;
  }
  fs::path dir_;
};

TEST_F(RunCli, ReachesTheGoalAndWritesEveryOutput) {
  const auto r = run(render("0,90,180"), "--goal-angles 90,0,270");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("success"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("with 0 replans"), std::string::npos) << r.out;
  for (const char* name : {"plan.txt", "targets.json", "log.jsonl", "storyboard.svg", "summary.json"})
    EXPECT_TRUE(fs::exists(dir_ / "out" / name)) << name;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "FAILED.txt"));
  EXPECT_FALSE(fs::exists(dir_ / "out" / ".partial"));
  const nlohmann::json summary = nlohmann::json::parse(slurp(dir_ / "out" / "summary.json"));
  EXPECT_EQ(summary.at("replans"), 0);
  EXPECT_NE(slurp(dir_ / "out" / "storyboard.svg").find("<svg"), std::string::npos);
}

#ifdef ARTIPLAN_HAVE_ROBOT
TEST_F(RunCli, WithMotionsTheArmsExecuteEveryStepWithoutCollisions) {
  // The planner asks the arms, so the plan it returns is executable as it is: both arms' timed trajectories are
  // written, and the independent witness (DH kinematics, capsules, dense sampling) sees no contact in them.
  const auto r = run(render("0,90,180"), "--goal-angles 90,0,270 --motions");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  for (const char* name : {"trajectory.json", "trajectory.csv", "trajectory.svg", "targets.json"})
    EXPECT_TRUE(fs::exists(dir_ / "out" / name)) << name;
  const nlohmann::json trajectory = nlohmann::json::parse(slurp(dir_ / "out" / "trajectory.json"));
  EXPECT_EQ(trajectory.at("format"), "artiplan-trajectory");
  artiplan::robot::independent::World world;
  world.table_x = 0.5;                                                  // scene_near.json
  world.base_x = -0.1, world.base_y = -0.05, world.base_theta_deg = 0;  // three_links.json
  world.lengths = {0.2, 0.2, 0.2};
  world.absolute_deg = {0, 90, 180};
  const artiplan::robot::independent::Verdict verdict =
      artiplan::robot::independent::check_trajectory(trajectory, world);
  EXPECT_FALSE(verdict.collision) << *verdict.collision;
  EXPECT_GT(verdict.samples, 1000u);
}
#endif

TEST_F(RunCli, ADisturbanceIsNoticedAndReplanned) {
  const auto r = run(render("0,90,180"), "--goal-angles 90,0,270 --disturb 1:3:-90");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("replanning"), std::string::npos) << r.out;
  const nlohmann::json summary = nlohmann::json::parse(slurp(dir_ / "out" / "summary.json"));
  EXPECT_GE(summary.at("replans").get<int>(), 1);
}

TEST_F(RunCli, MissingImageIsBadInputAndWritesNothing) {
  const auto r = run(path("no-such.png"), "--goal-angles 90,0,270");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("no-such.png"), std::string::npos) << r.err;
  expect_no_success_files();
}

TEST_F(RunCli, AnImageWithoutTagsIsAPerceptionError) {
  const std::string blank = render("0,90,180", "--camera '" + kPipelineData + "camera_away.json'");
  const auto r = run(blank, "--goal-angles 90,0,270");
  EXPECT_EQ(r.exit_code, 7) << r.err;
  EXPECT_NE(r.err.find("not found"), std::string::npos) << r.err;
  expect_no_success_files();
  EXPECT_TRUE(fs::exists(dir_ / "out" / "FAILED.txt"));
}

TEST_F(RunCli, AGoalThatCollidesWithItselfIsUnsolvable) {
  // l2 folded back onto l1: every plan to it passes through (ends in) a self-collision, which the run forbids.
  const auto r = run(render("0,90,180"), "--goal-angles 0,180,180");
  EXPECT_EQ(r.exit_code, 4) << r.out << r.err;
  expect_no_success_files();
}

TEST_F(RunCli, AnObjectOutOfReachIsUnreachable) {
  const auto r = run(render("0,90,180"), "--goal-angles 90,0,270", "scene_far.json");
  EXPECT_EQ(r.exit_code, 8) << r.out << r.err;
  EXPECT_NE(r.err.find("arm"), std::string::npos) << r.err;
  expect_no_success_files();
}

TEST_F(RunCli, ABadDisturbanceIsBadInput) {
  const auto r = run(render("0,90,180"), "--goal-angles 90,0,270 --disturb one:two");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  expect_no_success_files();
}

}  // namespace

#endif
