// plan-solve calibrate: a camera's intrinsics and lens distortion from views of a tag board, or its pose on the
// table from the reference tags, written as the camera JSON that perceive and run read.

#include <cstdio>
#include <iostream>

#include "artiplan/articulated/object_file.hpp"
#include "artiplan/perception/calibrate.hpp"
#include "artiplan/perception/perceive.hpp"
#include "commands.hpp"

namespace artiplan::cli {
namespace {

namespace perception = artiplan::perception;

struct CalibrateArguments {
  std::vector<std::string> images;
  std::string camera_path, object_path, board_path, output, distortion = "standard", name = "calibrated";
  bool intrinsics = false;
  std::size_t min_tags = 4;
};

std::string format(const char* pattern, double a, double b = 0, double c = 0) {
  char text[160];
  std::snprintf(text, sizeof text, pattern, a, b, c);
  return text;
}

void print_issues(const std::vector<perception::Issue>& issues) {
  for (const perception::Issue& issue : issues)
    std::cerr << "plan-solve: " << (issue.severity == perception::Severity::error ? "error" : "warning") << ": "
              << issue.message << " [" << perception::to_string(issue.kind) << "]\n";
}

int calibrate_intrinsics(const CalibrateArguments& a, const std::vector<cv::Mat>& images) {
  if (a.board_path.empty())
    throw std::invalid_argument("--intrinsics needs --board (the tag board shown in the images)");
  perception::IntrinsicsOptions options;
  options.distortion = perception::parse_distortion_model(a.distortion);
  options.min_tags_per_image = a.min_tags;
  options.camera_name = a.name;
  const perception::IntrinsicsCalibration result =
      perception::calibrate_intrinsics(images, perception::load_tag_board(a.board_path), options);
  for (std::size_t i = 0; i < images.size(); ++i)
    std::cout << a.images[i] << ": "
              << (result.tags_used[i] > 0 ? std::to_string(result.tags_used[i]) + " board tags, " +
                                                format("%.3f px", result.image_rms_px[i])
                                          : std::string("left out (too few board tags)"))
              << "\n";
  const perception::CameraDescription& c = result.camera;
  std::cout << format("fx %.2f fy %.2f cx %.2f", c.fx, c.fy, c.cx) << format(" cy %.2f; ", c.cy)
            << format("k1 %.4f k2 %.4f p1 %.5f", c.distortion[0], c.distortion[1], c.distortion[2])
            << format(" p2 %.5f k3 %.4f; ", c.distortion[3], c.distortion[4])
            << format("RMS reprojection error %.3f px\n", result.rms_px);
  write_file(a.output, perception::write_camera_description(c));
  std::cout << "wrote " << a.output << " (pose from the reference tag; run calibrate --camera for a fixed pose)\n";
  return exit_ok;
}

int calibrate_pose(const CalibrateArguments& a, const std::vector<cv::Mat>& images) {
  if (a.camera_path.empty()) throw std::invalid_argument("calibrating the pose needs --camera (its intrinsics)");
  const perception::CameraDescription camera = perception::load_camera_description(a.camera_path);
  std::string family = "tag36h11";
  std::vector<perception::PlacedTag> references;
  std::map<int, double> on_table;
  if (!a.object_path.empty()) {
    const articulated::ObjectDescription object = articulated::load_object_description(a.object_path);
    family = object.tag_family;
    references = perception::reference_layout(camera, object.reference_tag_id, object.tag_size_m);
    for (const articulated::LinkTag& tag : object.tags) on_table[tag.tag_id] = object.tag_size_m;
  }
  if (!a.board_path.empty()) {  // a board lying on the table, its origin the table's
    const perception::TagBoard board = perception::load_tag_board(a.board_path);
    family = board.tag_family;
    references = board.tags;
  }
  if (references.empty() && !camera.reference_tags.empty())
    references = perception::reference_layout(camera, -1, camera.reference_tag_size_m);
  if (references.empty())
    throw std::invalid_argument(
        "no reference tag: give --object (its reference tag), --board, or a camera file "
        "with pose.reference_tags");
  for (const perception::PlacedTag& tag : references)
    if (!(tag.size_m > 0))
      throw std::invalid_argument("reference tag " + std::to_string(tag.id) + " has no size: give its size_m");
  const perception::PoseCalibration result = perception::calibrate_pose(images, camera, family, references, on_table);
  for (std::size_t i = 0; i < result.frame.frames.size(); ++i) {
    const perception::TableFrame& f = result.frame.frames[i];
    std::cout << a.images[i] << ": " << f.reference_ids.size() << " reference and " << f.plane_ids.size()
              << " other tag(s) on the table" << format(", fit %.3f px", f.rms_px) << "\n";
  }
  const cv::Vec3d centre = result.camera.pose->centre_in_table();
  std::cout << format("camera at (%.4f, %.4f, %.4f) m", centre[0], centre[1], centre[2])
            << format(", tilt %.2f deg", perception::tilt_of(*result.camera.pose));
  if (images.size() > 1)
    std::cout << format("; images agree within %.3f deg, %.1f mm", result.frame.spread_deg,
                        result.frame.spread_m * 1000);
  std::cout << "\n";
  write_file(a.output, perception::write_camera_description(result.camera));
  std::cout << "wrote " << a.output << "\n";
  return exit_ok;
}

int run_calibrate(const CalibrateArguments& a) {
  try {
    std::vector<cv::Mat> images;
    for (const std::string& path : a.images) images.push_back(perception::load_image(path));
    return a.intrinsics ? calibrate_intrinsics(a, images) : calibrate_pose(a, images);
  } catch (const perception::PerceptionError& e) {
    print_issues(e.issues());
    return e.kind() == perception::IssueKind::image_unreadable ? exit_bad_input : exit_perception;
  } catch (const std::exception& e) {  // unreadable or malformed files, bad options
    std::cerr << "plan-solve: error: " << e.what() << "\n";
    return exit_bad_input;
  }
}

}  // namespace

Command calibrate_command() {
  return {"calibrate",
          "Calibrate a camera from tag images: intrinsics and distortion from views of a tag board (--intrinsics), or "
          "its pose on the table from the reference tags; writes the camera JSON",
          [](CLI::App& app) -> Runner {
            auto a = std::make_shared<CalibrateArguments>();
            app.add_option("images", a->images, "camera images (PNG, JPEG)")->required();
            app.add_flag("--intrinsics", a->intrinsics,
                         "estimate fx, fy, cx, cy and the distortion from views of --board at different angles");
            app.add_option("--board", a->board_path,
                           "tag board (JSON): seen in the images (--intrinsics), or lying on the table as its "
                           "reference tags (pose)")
                ->check(CLI::ExistingFile);
            app.add_option("--camera", a->camera_path, "pose: the camera description whose intrinsics are used")
                ->check(CLI::ExistingFile);
            app.add_option("--object", a->object_path,
                           "pose: the object description (its reference tag; its link tags also fix the table plane)")
                ->check(CLI::ExistingFile);
            app.add_option("--distortion", a->distortion, "--intrinsics: coefficients to estimate")
                ->check(CLI::IsMember({"none", "radial", "standard", "full"}));
            app.add_option("--min-tags", a->min_tags, "--intrinsics: an image with fewer board tags is left out")
                ->check(CLI::Range(1, 1000));
            app.add_option("--name", a->name, "--intrinsics: the camera's name in the file");
            app.add_option("-o,--output", a->output, "camera description (JSON) to write")->required();
            return [a] { return run_calibrate(*a); };
          }};
}

}  // namespace artiplan::cli
