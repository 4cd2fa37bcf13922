// plan-solve calibrate, end to end: intrinsics from rendered views of a tag board, the pose from the board lying on
// the table, and the exit codes of bad input and failed calibrations.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "run_command.hpp"

#ifdef ARTIPLAN_HAVE_PERCEPTION

namespace {

using artiplan::testing::run_plan_solve;
using artiplan::testing::slurp;
namespace fs = std::filesystem;

class CalibrateCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("artiplan-calibrate-cli-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    std::ofstream(path("board.json"))
        << R"({"tag_family": "tag36h11", "grid": {"rows": 3, "columns": 4, "tag_size_m": 0.045, "pitch_m": 0.07}})";
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // A 320x240 camera (fx 310, k1 -0.15) at `eye` looking at the board's centre.
  std::string camera_file(const std::string& name, const std::string& eye, bool with_pose = true) {
    std::ofstream(path(name)) << R"({"width": 320, "height": 240,
        "intrinsics": {"fx": 310, "fy": 308, "cx": 161, "cy": 118}, "distortion": {"k1": -0.15, "k2": 0.02},
        "pose": )"
                              << (with_pose ? R"({"look_at": {"eye": )" + eye + R"(, "target": [0, 0, 0]}})"
                                            : std::string(R"({"from_reference_tag": true})"))
                              << "}";
    return path(name);
  }
  std::string render_board(const std::string& name, const std::string& eye) {
    const auto r =
        run_plan_solve("render --board '" + path("board.json") + "' --camera '" + camera_file(name + ".json", eye) +
                       "' --noise 2 --supersampling 1 -o '" + path(name + ".png") + "'");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return "'" + path(name + ".png") + "'";
  }
  fs::path dir_;
};

TEST_F(CalibrateCli, IntrinsicsFromBoardViewsThenPoseFromTheBoardOnTheTable) {
  std::string views;
  for (const char* eye : {"[0, 0.01, 0.36]", "[0.18, 0.02, 0.32]", "[0, -0.2, 0.32]", "[-0.16, 0.15, 0.32]",
                          "[0.15, 0.16, 0.34]", "[-0.1, -0.1, 0.36]"})
    views += render_board("view" + std::to_string(views.size()), eye) + " ";
  auto r = run_plan_solve("calibrate " + views + "--intrinsics --board '" + path("board.json") + "' -o '" +
                          path("intrinsics.json") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("RMS reprojection error"), std::string::npos) << r.out;
  const auto intrinsics = nlohmann::json::parse(slurp(path("intrinsics.json")));
  EXPECT_NEAR(intrinsics["intrinsics"]["fx"].get<double>(), 310, 310 * 0.02);
  // The lens's radial factor near the image corner (k1 and k2 trade off against each other; their effect does not).
  const double r2 = 0.45 * 0.45 + 0.35 * 0.35;
  const double k1 = intrinsics["distortion"]["k1"].get<double>(), k2 = intrinsics["distortion"]["k2"].get<double>();
  EXPECT_LT(std::abs((k1 * r2 + k2 * r2 * r2) - (-0.15 * r2 + 0.02 * r2 * r2)) * std::sqrt(r2) * 310, 1.5);
  EXPECT_TRUE(intrinsics["pose"]["from_reference_tag"].get<bool>());

  // The pose: the board lies on the table and defines its frame.
  const std::string scene = render_board("scene", "[0.1, -0.3, 0.42]");
  r = run_plan_solve("calibrate " + scene + " " + scene + " --camera '" + camera_file("pinned.json", "", false) +
                     "' --board '" + path("board.json") + "' -o '" + path("posed.json") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("images agree"), std::string::npos) << r.out;
  const auto posed = nlohmann::json::parse(slurp(path("posed.json")));
  const auto position = posed["pose"]["position"];
  EXPECT_NEAR(position[0].get<double>(), 0.1, 0.005);
  EXPECT_NEAR(position[1].get<double>(), -0.3, 0.005);
  EXPECT_NEAR(position[2].get<double>(), 0.42, 0.005);
  EXPECT_FALSE(posed["pose"].contains("from_reference_tag"));
}

TEST_F(CalibrateCli, BadInputAndFailedCalibrations) {
  const std::string view = render_board("one", "[0, 0.01, 0.5]");
  auto r = run_plan_solve("calibrate " + view + " --intrinsics -o '" + path("c.json") + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--board"), std::string::npos) << r.err;
  r = run_plan_solve("calibrate " + view + " --intrinsics --board '" + path("board.json") + "' -o '" + path("c.json") +
                     "'");
  EXPECT_EQ(r.exit_code, 7) << r.err;
  EXPECT_NE(r.err.find("only 1 of 1 images"), std::string::npos) << r.err;
  std::ofstream(path("junk.png")) << "not an image";
  r = run_plan_solve("calibrate '" + path("junk.png") + "' --intrinsics --board '" + path("board.json") + "' -o '" +
                     path("c.json") + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("junk.png"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("c.json")));
}

}  // namespace

#endif
