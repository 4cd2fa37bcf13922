// plan-solve render / perceive: synthetic camera images of an object, and images read back as planning problems.

#include <iostream>
#include <optional>
#include <sstream>

#include "artiplan/articulated/object_file.hpp"
#include "artiplan/perception/camera.hpp"
#include "artiplan/perception/perceive.hpp"
#include "artiplan/perception/problem.hpp"
#include "artiplan/perception/render.hpp"
#include "commands.hpp"

namespace artiplan::cli {
namespace {

namespace perception = artiplan::perception;

void print_issues(const std::vector<perception::Issue>& issues, const std::string& prefix) {
  for (const perception::Issue& issue : issues)
    std::cerr << "plan-solve: " << (issue.severity == perception::Severity::error ? "error" : "warning") << ": "
              << prefix << issue.message << " [" << perception::to_string(issue.kind) << "]\n";
}

struct RenderArguments {
  std::string object_path, camera_path, board_path, output;
  std::vector<double> angles;
  bool joint_angles = false;
  perception::RenderOptions options;
};

int run_render(const RenderArguments& a) {
  try {
    const perception::CameraDescription camera = perception::load_camera_description(a.camera_path);
    perception::Scene scene;
    if (!a.board_path.empty()) {
      scene = perception::board_scene(perception::load_tag_board(a.board_path));
    } else {
      if (a.object_path.empty() || a.angles.empty())
        throw std::invalid_argument("render needs --object and --angles, or --board");
      const articulated::ObjectDescription object = articulated::load_object_description(a.object_path);
      const std::vector<double> absolute = a.joint_angles ? articulated::to_absolute(a.angles) : a.angles;
      scene = perception::make_scene(object, absolute, camera);
    }
    perception::write_png(a.output, perception::render_scene(scene, camera, a.options));
  } catch (const std::exception& e) {
    std::cerr << "plan-solve: error: " << e.what() << "\n";
    return exit_bad_input;
  }
  std::cout << "wrote " << a.output << "\n";
  return exit_ok;
}

struct PerceiveArguments {
  std::vector<std::string> images;
  std::string object_path, camera_path, model = "conditional", output, goal_image, name = "perceived";
  std::vector<double> goal_angles;
  perception::PerceptionOptions options;
};

int run_perceive(PerceiveArguments& a) {
  articulated::ObjectDescription object;
  perception::CameraDescription camera;
  std::vector<int> goal;
  try {
    a.options.model = a.model == "basic" ? articulated::Model::basic : articulated::Model::conditional;
    object = articulated::load_object_description(a.object_path);
    camera = perception::load_camera_description(a.camera_path);
    (void)perception::discretise({}, a.options.granularity_deg);
    if (!a.goal_angles.empty())
      goal = perception::goal_steps_from_angles(a.goal_angles, object.object.num_links(), a.options.granularity_deg);
  } catch (const std::exception& e) {
    std::cerr << "plan-solve: error: " << e.what() << "\n";
    return exit_bad_input;
  }
  const std::string scene_name = a.images.size() == 1 ? a.images.front() : std::to_string(a.images.size()) + " images";
  std::string stage = "";
  try {
    std::vector<cv::Mat> images;
    for (const std::string& path : a.images) images.push_back(perception::load_image(path));
    const perception::Perception initial = perception::perceive_frames(images, object, camera, a.options);
    print_issues(initial.issues, scene_name + ": ");
    if (!a.goal_image.empty()) {
      stage = a.goal_image + ": ";
      const perception::Perception target =
          perception::perceive(perception::load_image(a.goal_image), object, camera, a.options);
      print_issues(target.issues, stage);
      goal = target.configuration_steps;
    }
    if (goal.empty()) goal = initial.configuration_steps;
    const std::string problem = perception::perceived_problem(initial, goal, a.name);
    if (a.output.empty()) {
      std::cout << problem;  // its header comment holds the link table
    } else {
      write_file(a.output, problem);
      std::istringstream table(perception::format_link_table(initial));
      for (std::string line; std::getline(table, line);) std::cout << "; " << line << "\n";
      std::cout << "; wrote " << a.output << "\n";
    }
  } catch (const perception::PerceptionError& e) {
    print_issues(e.issues(), stage.empty() ? scene_name + ": " : stage);
    // An image that cannot be decoded (or does not fit the camera) is bad input, not a failed reading.
    return e.kind() == perception::IssueKind::image_unreadable ? exit_bad_input : exit_perception;
  } catch (const std::invalid_argument& e) {
    std::cerr << "plan-solve: error: " << stage << e.what() << "\n";
    return exit_bad_input;
  } catch (const std::runtime_error& e) {
    std::cerr << "plan-solve: error: " << e.what() << "\n";
    return exit_bad_input;
  }
  return exit_ok;
}

Command render_command() {
  return {
      "render", "Draw a synthetic camera image of an object at given link orientations (PNG)",
      [](CLI::App& app) -> Runner {
        auto a = std::make_shared<RenderArguments>();
        auto* object =
            app.add_option("--object", a->object_path, "object description (JSON)")->check(CLI::ExistingFile);
        app.add_option("--camera", a->camera_path, "camera description (JSON)")->required()->check(CLI::ExistingFile);
        auto* angles =
            app.add_option("--angles", a->angles, "absolute link orientations in degrees, l1..ln (comma separated)")
                ->delimiter(',');
        app.add_option("--board", a->board_path, "draw this tag board (JSON) alone instead of an object")
            ->check(CLI::ExistingFile)
            ->excludes(object)
            ->excludes(angles);
        app.add_flag("--joint-angles", a->joint_angles, "--angles are joint angles j1..jn instead");
        app.add_option("--noise", a->options.noise_sigma, "sensor noise sigma, grey levels")
            ->check(CLI::NonNegativeNumber);
        app.add_option("--blur", a->options.blur_sigma_px, "Gaussian blur sigma, pixels")
            ->check(CLI::NonNegativeNumber);
        app.add_option("--brightness", a->options.brightness, "gain on the image (1 = as drawn)")
            ->check(CLI::Range(0.05, 4.0));
        app.add_option("--tilt", a->options.tilt_deg, "re-pose the camera at this tilt from vertical (degrees)")
            ->check(CLI::Range(0.0, 80.0));
        app.add_option("--seed", a->options.seed, "noise seed");
        app.add_option("--supersampling", a->options.supersampling, "samples per pixel per axis")
            ->check(CLI::Range(1, 8));
        app.add_option("-o,--output", a->output, "PNG file to write")->required();
        return [a] { return run_render(*a); };
      }};
}

Command perceive_command() {
  return {
      "perceive", "Read an object's configuration from a camera image and write the planning problem",
      [](CLI::App& app) -> Runner {
        auto a = std::make_shared<PerceiveArguments>();
        app.add_option("images", a->images,
                       "camera image(s) (PNG, JPEG) of the same still scene; several are fused (median per link)")
            ->required();
        app.add_option("--object", a->object_path, "object description (JSON)")->required()->check(CLI::ExistingFile);
        app.add_option("--camera", a->camera_path, "camera description (JSON)")->required()->check(CLI::ExistingFile);
        app.add_option("--model", a->model, "basic (joint angles) or conditional (absolute orientations)")
            ->check(CLI::IsMember({"basic", "conditional"}));
        app.add_option("--granularity", a->options.granularity_deg, "rotation step in degrees (divides 360)")
            ->required();
        auto* goal_angles = app.add_option("--goal-angles", a->goal_angles,
                                           "goal: absolute link orientations in degrees (comma separated)")
                                ->delimiter(',');
        app.add_option("--goal-image", a->goal_image, "goal: read from a second image")->excludes(goal_angles);
        app.add_option("--tolerance", a->options.angle_tolerance_deg,
                       "largest distance from an allowed angle before it is ambiguous (default min(δ/4, 10))");
        app.add_option("--max-gap", a->options.max_joint_gap_m, "largest joint gap between links, metres");
        app.add_option("--max-base-offset", a->options.max_base_offset_m,
                       "largest distance of j1 from the object's base, metres (default: not checked)");
        app.add_option("--max-tilt", a->options.max_tilt_deg, "largest tag tilt out of the table plane, degrees");
        app.add_flag("--strict-tags", a->options.unknown_tag_is_error, "an unknown tag id is an error");
        app.add_option("--held-links", a->options.held_links,
                       "links held by an arm (1-based, comma separated): their hidden tags are tag-occluded")
            ->delimiter(',');
        app.add_option("--max-frame-spread", a->options.max_frame_spread_deg,
                       "several images: largest spread of a link's orientation before it is unstable, degrees");
        app.add_option("--name", a->name, "problem name");
        app.add_option("-o,--output", a->output, "problem file to write (default: standard output)");
        return [a] { return run_perceive(*a); };
      }};
}

}  // namespace

std::vector<Command> perception_commands() {
  return {render_command(), perceive_command()};
}

}  // namespace artiplan::cli
