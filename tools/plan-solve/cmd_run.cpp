// plan-solve run: the whole loop of the seed paper's architecture on the bundled simulator.

#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include "artiplan/articulated/decoding.hpp"
#include "artiplan/articulated/object_file.hpp"
#include "artiplan/pddl/diagnostics.hpp"
#include "artiplan/perception/perceive.hpp"
#include "artiplan/perception/problem.hpp"
#include "artiplan/pipeline/executor.hpp"
#include "artiplan/pipeline/loop.hpp"
#include "artiplan/pipeline/report.hpp"
#include "artiplan/robot/collision.hpp"
#include "artiplan/robot/scene.hpp"
#include "artiplan/robot/targets.hpp"
#include "artiplan/robot/urdf.hpp"
#include "commands.hpp"

namespace artiplan::cli {

namespace {

namespace fs = std::filesystem;

struct RunArguments {
  std::vector<std::string> images;
  std::size_t frames = 1;
  std::string object, camera, scene, goal_angles, goal_image, model = "conditional", engine = "auto", out = "run";
  std::string robot, workspace;
  bool allow_collisions = false;
  bool motions = false;
  int granularity = 90;
  double time_limit = 60;
  std::vector<std::string> disturbances;
  std::size_t max_replans = 3;
  double actuation_sigma = 0;
};

std::vector<double> parse_numbers(const std::string& text) {
  std::vector<double> numbers;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    double value = 0;
    try {
      value = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size()) throw std::invalid_argument("not a number: '" + item + "'");
    numbers.push_back(value);
  }
  return numbers;
}

pipeline::Disturbance parse_disturbance(const std::string& text) {
  // STEP:LINK:DEG
  const std::size_t a = text.find(':'), b = text.find(':', a == std::string::npos ? a : a + 1);
  if (a == std::string::npos || b == std::string::npos)
    throw std::invalid_argument("--disturb wants STEP:LINK:DEG, not '" + text + "'");
  try {
    pipeline::Disturbance d;
    d.after_step = std::stoul(text.substr(0, a));
    d.link = std::stoul(text.substr(a + 1, b - a - 1));
    d.degrees = std::stod(text.substr(b + 1));
    if (d.after_step == 0 || d.link == 0) throw std::invalid_argument("zero");
    return d;
  } catch (const std::exception&) {
    throw std::invalid_argument("--disturb wants STEP:LINK:DEG with STEP, LINK >= 1, not '" + text + "'");
  }
}

// Output goes to DIR/.partial first and is moved into DIR only when the run succeeded, so that a failed run
// never leaves files that look like a success (it leaves DIR/FAILED.txt with the reason instead).
class OutputDirectory {
 public:
  explicit OutputDirectory(fs::path dir) : dir_(std::move(dir)), partial_(dir_ / ".partial") {
    fs::create_directories(dir_);
    for (const char* name : {"plan.txt", "targets.json", "log.jsonl", "storyboard.svg", "summary.json", "FAILED.txt"})
      fs::remove(dir_ / name);
    for (const auto& entry : fs::directory_iterator(dir_)) {
      const std::string name = entry.path().filename().string();
      if (name.rfind("plan-", 0) == 0 || name.rfind("targets-", 0) == 0 || name.rfind("trajectory", 0) == 0)
        fs::remove(entry.path());
    }
    fs::remove_all(partial_);
    fs::create_directories(partial_);
  }
  void write(const std::string& name, const std::string& text) {
    write_file((partial_ / name).string(), text);
    names_.push_back(name);
  }
  void commit() {
    for (const std::string& name : names_) fs::rename(partial_ / name, dir_ / name);
    fs::remove_all(partial_);
  }
  void fail(const std::string& reason) {
    std::error_code ignored;
    fs::remove_all(partial_, ignored);
    write_file((dir_ / "FAILED.txt").string(), reason + "\n");
  }
  [[nodiscard]] fs::path path(const std::string& name) const { return dir_ / name; }

 private:
  fs::path dir_, partial_;
  std::vector<std::string> names_;
};

int run(const RunArguments& args) {
  // From here on every failure leaves FAILED.txt with the reason in DIR, and the outputs of an earlier run are gone:
  // nothing in DIR can be mistaken for this run's success.
  std::optional<OutputDirectory> out;
  try {
    out.emplace(args.out);
  } catch (const std::exception& e) {
    std::cerr << "plan-solve run: error: cannot use output directory " << args.out << ": " << e.what() << "\n";
    return exit_bad_input;
  }
  auto fail = [&](int code, const std::string& reason) {
    out->fail(reason);
    std::cerr << "plan-solve run: " << reason << "\n";
    return code;
  };
  // An image file that cannot be read is bad input, as for `perceive`; anything seen in an image is perception.
  auto fail_perception = [&](const perception::PerceptionError& e) {
    const bool unreadable = e.kind() == perception::IssueKind::image_unreadable;
    return fail(unreadable ? exit_bad_input : exit_perception,
                std::string(unreadable ? "error: " : "perception error: ") + e.what());
  };

  // ---- inputs (exit 2 on anything unreadable or inconsistent)
  pipeline::LoopConfig config;
  std::vector<int> goal_steps;
  try {
    config.object = articulated::load_object_description(args.object);
    config.camera = perception::load_camera_description(args.camera);
    config.scene = args.scene.empty() ? robot::Scene{} : robot::load_scene(args.scene);
    const std::string urdf = args.robot.empty() ? bundled_directory("robots") + "/baxter.urdf" : args.robot;
    config.arms = robot::make_arms(robot::RobotModel::from_file(urdf), config.scene);
    if (args.robot.empty())  // the bundled Baxter's collision shapes: footprints always, motions with --motions
      config.collision_geometry =
          robot::load_collision_geometry(bundled_directory("robots") + "/baxter_collision.json");
    config.plan_motions = args.motions;
    if (args.motions && !config.collision_geometry)
      throw std::invalid_argument(
          "--motions needs the collision shapes of the robot; they are bundled for Baxter only");
    if (args.model != "basic" && args.model != "conditional")
      throw std::invalid_argument("--model must be basic or conditional, not " + args.model);
    config.perception.model = args.model == "basic" ? articulated::Model::basic : articulated::Model::conditional;
    config.perception.granularity_deg = args.granularity;
    config.search.engine = args.engine;
    config.search.limits.time_seconds = args.time_limit;
    config.domains_directory = domains_directory();
    config.max_replans = args.max_replans;
    config.frames_per_look = args.frames;
    config.collision_free = !args.allow_collisions;
    if (!args.workspace.empty()) {
      const std::vector<double> w = parse_numbers(args.workspace);
      if (w.size() != 4 || w[0] >= w[1] || w[2] >= w[3])
        throw std::invalid_argument("--workspace wants MIN_X,MAX_X,MIN_Y,MAX_Y (metres, table frame), not " +
                                    args.workspace);
      config.workspace = {w[0], w[1], w[2], w[3]};
    }
  } catch (const std::exception& e) {
    return fail(exit_bad_input, std::string("error: ") + e.what());
  }
  pipeline::SimulatorOptions simulator;
  simulator.actuation_sigma_deg = args.actuation_sigma;
  std::vector<double> world;
  try {
    for (const std::string& d : args.disturbances) simulator.disturbances.push_back(parse_disturbance(d));
    // The simulated world starts where the first image (or images, fused) shows the object.
    std::vector<cv::Mat> first_images;
    for (const std::string& path : args.images) first_images.push_back(perception::load_image(path));
    const perception::Perception start =
        perception::perceive_frames(first_images, config.object, config.camera, config.perception);
    world = start.absolute_deg();
    config.first_perception = start;
    if (!args.goal_image.empty()) {
      const perception::Perception goal = perception::perceive(perception::load_image(args.goal_image), config.object,
                                                               config.camera, config.perception);
      goal_steps = goal.configuration_steps;
    } else if (!args.goal_angles.empty()) {
      goal_steps = perception::goal_steps_from_angles(parse_numbers(args.goal_angles), config.object.object.num_links(),
                                                      args.granularity);
    } else {
      throw std::invalid_argument("give the goal with --goal-angles or --goal-image");
    }
  } catch (const perception::PerceptionError& e) {
    return fail_perception(e);
  } catch (const std::exception& e) {
    return fail(exit_bad_input, std::string("error: ") + e.what());
  }
  config.goal_steps = goal_steps;

  pipeline::SimulatedExecutor executor(config.object, config.camera, world, simulator);
  struct Progress : pipeline::LoopObserver {
    void on_plan(const pipeline::PlanRecord& p) override {
      std::cout << (p.replan == 0 ? "plan" : "replan " + std::to_string(p.replan)) << ": " << p.steps.size()
                << " steps (" << p.optimal_length << " without the geometric limits), engine " << p.engine << ", "
                << p.statistics.total_seconds << " s\n";
    }
    void on_step(const pipeline::LogEntry& e) override {
      std::cout << "  step " << e.step << " " << e.action << (e.agrees ? "" : "  -> the scene disagrees: replanning")
                << "\n";
    }
  } progress;

  const int delta = args.granularity;
  pipeline::LoopResult result;
  try {
    result = pipeline::run_loop(config, executor, &progress);
  } catch (const perception::PerceptionError& e) {
    return fail_perception(e);
  } catch (const pipeline::LoopError& e) {
    return fail(exit_code(e.code()), std::string("error: ") + e.what());
  } catch (const pddl::PddlError& e) {
    out->fail(e.what());
    std::cerr << "plan-solve run: error in a generated problem:\n" << e.diagnostics().format();
    return exit_internal;
  }

  // ---- outputs
  for (const pipeline::ReportFile& file : pipeline::run_report(config, result)) out->write(file.name, file.text);

  std::cout << "initial configuration: " << pipeline::degrees_text(result.initial_steps, delta) << "\n"
            << "goal configuration:    " << pipeline::degrees_text(goal_steps, delta) << "\n";
  if (!result.plans.empty())
    // The closed-form optimum ignores the workspace and self-collision limits the search respects, so a plan
    // that detours around them is longer without being worse.
    std::cout << "first plan: " << result.plans[0].steps.size() << " steps; unconstrained optimum "
              << result.plans[0].optimal_length
              << (config.collision_free || config.workspace.bounded() ? " (ignores workspace and collisions)" : "")
              << "\n";
  std::cout << "executed " << result.log.size() << " steps with " << result.replans << " replans\n";
  if (!result.goal_reached) {
    out->fail("aborted: " + result.reason);
    std::cerr << "plan-solve run: aborted: " << result.reason << "\n";
    return exit_aborted;
  }
  out->commit();
  std::cout << "storyboard: " << out->path("storyboard.svg").string() << "\n"
            << "success: the goal configuration is seen after " << result.log.size() << " steps\n";
  return exit_ok;
}

}  // namespace

Command run_command() {
  return Command{
      "run", "perceive -> plan -> targets -> execute (simulated) -> perceive -> replan, until the goal is seen",
      [](CLI::App& app) -> Runner {
        auto args = std::make_shared<RunArguments>();
        app.add_option("--image", args->images,
                       "camera image of the start scene (PNG/JPEG); repeat it for several images, fused per link")
            ->required();
        app.add_option("--frames", args->frames, "images fused each time the loop looks after a step")
            ->capture_default_str()
            ->check(CLI::Range(1, 20));
        app.add_option("--object", args->object, "object description (JSON)")->required();
        app.add_option("--camera", args->camera, "camera description (JSON)")->required();
        app.add_option("--scene", args->scene, "robot scene (JSON; default: Baxter at the simulated table)");
        app.add_option("--goal-angles", args->goal_angles,
                       "goal: absolute link orientations, degrees, comma-separated");
        app.add_option("--goal-image", args->goal_image, "goal: an image of the goal configuration");
        app.add_option("--model", args->model, "basic or conditional")->capture_default_str();
        app.add_option("--granularity", args->granularity, "degrees per step (divides 360)")->capture_default_str();
        app.add_option("--engine", args->engine, "search engine")->capture_default_str();
        app.add_option("--time-limit", args->time_limit, "seconds per plan")->capture_default_str();
        app.add_option("--disturb", args->disturbances, "STEP:LINK:DEG: knock LINK by DEG after STEP (repeatable)");
        app.add_option("--actuation-noise", args->actuation_sigma, "σ of the rotation error, degrees");
        app.add_option("--max-replans", args->max_replans, "replans before giving up")->capture_default_str();
        app.add_option("--robot", args->robot, "URDF of the robot (default: the bundled Baxter)");
        app.add_option("--workspace", args->workspace,
                       "MIN_X,MAX_X,MIN_Y,MAX_Y: table area (m) plans keep the object in (seen and reachable)");
        app.add_flag("--motions", args->motions,
                     "plan asking the arms (only rotations they can execute), plan and check both arms' motions "
                     "(collisions, transits) and write timed trajectories");
        app.add_flag("--allow-self-collision", args->allow_collisions,
                     "let plans pass through configurations where the object lies on itself");
        app.add_option("--out", args->out, "output directory")->capture_default_str();
        return [args] { return run(*args); };
      }};
}

}  // namespace artiplan::cli
