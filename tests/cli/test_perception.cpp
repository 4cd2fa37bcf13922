// plan-solve render and perceive, end to end: files, exit codes, messages.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "run_command.hpp"

#ifdef ARTIPLAN_HAVE_PERCEPTION

namespace {

using artiplan::testing::run_plan_solve;
using artiplan::testing::slurp;
namespace fs = std::filesystem;

const std::string kPerceptionData = std::string(ARTIPLAN_TEST_DATA_DIR) + "/perception/";
const std::string kPerceptionObject =
    "--object '" + kPerceptionData + "three_links.json' --camera '" + kPerceptionData + "camera_small.json'";

class PerceptionCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("artiplan-perception-cli-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string render(const std::string& angles, const std::string& name, const std::string& extra = "") {
    const auto r = run_plan_solve("render " + kPerceptionObject + " --angles " + angles +
                                  " --noise 2 --seed 3 --supersampling 2 " + extra + " -o '" + path(name) + "'");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return path(name);
  }
  fs::path dir_;
};

TEST_F(PerceptionCli, RenderThenPerceiveWritesTheProblem) {
  const std::string scene = render("0,90,180", "scene.png");
  ASSERT_TRUE(fs::exists(scene));
  const auto r =
      run_plan_solve("perceive '" + scene + "' " + kPerceptionObject +
                     " --model conditional --granularity 90 --goal-angles 0,0,0 -o '" + path("p.pddl") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("abs_deg"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("l3"), std::string::npos);
  const std::string problem = slurp(path("p.pddl"));
  EXPECT_NE(problem.find("(define (problem perceived)"), std::string::npos) << problem;
}

TEST_F(PerceptionCli, ProblemGoesToStandardOutputWithoutOutputFile) {
  const std::string scene = render("0,90,0", "scene.png");
  const std::string goal = render("0,90,180", "goal.png");
  const auto r = run_plan_solve("perceive '" + scene + "' " + kPerceptionObject +
                                " --model basic --granularity 90 --goal-image '" + goal + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("; link"), std::string::npos);
  EXPECT_NE(r.out.find("(define (problem perceived)"), std::string::npos);
}

TEST_F(PerceptionCli, PerceptionFailureIsExitSeven) {
  const std::string scene = render("0,45,90", "ambiguous.png");
  const auto r = run_plan_solve("perceive '" + scene + "' " + kPerceptionObject + " --granularity 90");
  EXPECT_EQ(r.exit_code, 7) << r.err;
  EXPECT_NE(r.err.find("link l2 orientation"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("[ambiguous-angle]"), std::string::npos) << r.err;
}

TEST_F(PerceptionCli, BadInputIsExitTwo) {
  const std::string scene = render("0,90,0", "scene.png");
  // goal angle not on the grid
  auto r = run_plan_solve("perceive '" + scene + "' " + kPerceptionObject + " --granularity 90 --goal-angles 0,10,0");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("link l2"), std::string::npos) << r.err;
  // a camera file with a missing field
  std::ofstream(path("bad_camera.json"))
      << R"({"width": 320, "height": 240, "intrinsics": {"fx": 300, "fy": 300, "cy": 1},
                                                "pose": {"position": [0, 0, 1], "roll_pitch_yaw_deg": [180, 0, 0]}})";
  r = run_plan_solve("perceive '" + scene + "' --object '" + kPerceptionData + "three_links.json' --camera '" +
                     path("bad_camera.json") + "' --granularity 90");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("'intrinsics.cx' is missing"), std::string::npos) << r.err;
  // wrong number of angles to render
  r = run_plan_solve("render " + kPerceptionObject + " --angles 0,90 -o '" + path("x.png") + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("3 links but 2 angles"), std::string::npos) << r.err;
  // a granularity that does not divide 360
  r = run_plan_solve("perceive '" + scene + "' " + kPerceptionObject + " --granularity 7");
  EXPECT_EQ(r.exit_code, 2);
}

TEST_F(PerceptionCli, SeveralImagesAreFused) {
  const std::string a = render("0,90,180", "a.png");
  const std::string b = render("0,90,180", "b.png", "--brightness 0.8");
  auto r = run_plan_solve("perceive '" + a + "' '" + b + "' " + kPerceptionObject + " --granularity 90 -o '" +
                          path("p.pddl") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("median of 2 images"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("spread"), std::string::npos) << r.out;
  // The link moved between the images: refused, named.
  const std::string moved = render("0,90,160", "moved.png");
  r = run_plan_solve("perceive '" + a + "' '" + moved + "' " + kPerceptionObject + " --granularity 90");
  EXPECT_EQ(r.exit_code, 7) << r.err;
  EXPECT_NE(r.err.find("link l3 is unstable"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("[unstable-link]"), std::string::npos) << r.err;
  r = run_plan_solve("perceive '" + a + "' " + kPerceptionObject + " --granularity 90 --held-links 5");
  EXPECT_EQ(r.exit_code, 2) << r.err;
}

TEST_F(PerceptionCli, UnreadableImageIsBadInput) {
  std::ofstream(path("junk.png")) << "not an image";
  const auto r = run_plan_solve("perceive '" + path("junk.png") + "' " + kPerceptionObject + " --granularity 90");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("junk.png"), std::string::npos) << r.err;
}

}  // namespace

#endif
