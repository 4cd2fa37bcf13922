#include "artiplan/pipeline/report.hpp"

#include <nlohmann/json.hpp>

#include "artiplan/pipeline/storyboard.hpp"
#include "artiplan/robot/collision.hpp"
#include "artiplan/robot/targets.hpp"
#include "artiplan/robot/trajectory.hpp"

namespace artiplan::pipeline {

namespace {
using nlohmann::json;

json degrees(const std::vector<int>& steps, int delta) {
  json a = json::array();
  for (int s : steps) a.push_back(s * delta);
  return a;
}

std::vector<double> degrees_of(const std::vector<int>& steps, int delta) {
  std::vector<double> out;
  for (int k : steps) out.push_back(k * delta);
  return out;
}

// The steps actually executed, from the first perception, replans marked; then what was seen last.
std::vector<StoryboardPanel> executed_panels(const LoopResult& result, int delta) {
  std::vector<StoryboardPanel> panels;
  std::size_t plan_index = 0, step_in_plan = 0;
  for (const LogEntry& e : result.log) {
    if (e.plan != plan_index) plan_index = e.plan, step_in_plan = 0;
    const articulated::DecodedStep& s = result.plans[e.plan].steps[step_in_plan++];
    StoryboardPanel panel;
    panel.title = "step " + std::to_string(e.step) + ": j" + std::to_string(s.rotation.joint) +
                  (s.rotation.direction > 0 ? " +" : " -") + std::to_string(static_cast<int>(s.rotation.angle_deg));
    panel.absolute_deg = degrees_of(e.step == 1 ? result.initial_steps : result.log[e.step - 2].perceived_steps, delta);
    panel.joint = s.rotation.joint;
    panel.direction = s.rotation.direction;
    panel.replanned = e.plan > 0 && step_in_plan == 1;
    panels.push_back(std::move(panel));
  }
  StoryboardPanel last;
  last.title = result.goal_reached ? "goal seen" : "last seen";
  last.absolute_deg = degrees_of(result.final_steps, delta);
  panels.push_back(std::move(last));
  return panels;
}
// The arms from above at every executed step: each plan's targets give its steps' grasps.
void add_footprints(std::vector<StoryboardPanel>& panels, const LoopConfig& config, const LoopResult& result) {
  const robot::CollisionChecker checker(*config.collision_geometry, config.arms, config.scene, config.object.object);
  std::size_t first = 0;
  while (first < result.log.size()) {
    const std::size_t plan = result.log[first].plan;
    std::size_t end = first;
    while (end < result.log.size() && result.log[end].plan == plan) ++end;
    std::vector<StoryboardPanel> part(panels.begin() + static_cast<std::ptrdiff_t>(first),
                                      panels.begin() + static_cast<std::ptrdiff_t>(end));
    add_arm_footprints(part, result.plans[plan].targets, checker, config.scene);
    std::move(part.begin(), part.end(), panels.begin() + static_cast<std::ptrdiff_t>(first));
    first = end;
  }
}
}  // namespace

std::string degrees_text(const std::vector<int>& steps, int granularity_deg) {
  std::string text;
  for (std::size_t i = 0; i < steps.size(); ++i) text += (i ? "," : "") + std::to_string(steps[i] * granularity_deg);
  return text;
}

std::string log_line(const LogEntry& e, int granularity_deg) {
  return json{{"step", e.step},
              {"plan", e.plan},
              {"action", e.action},
              {"expected", degrees(e.expected_steps, granularity_deg)},
              {"perceived", degrees(e.perceived_steps, granularity_deg)},
              {"agrees", e.agrees},
              {"replanned", e.replanned}}
      .dump();
}

std::vector<ReportFile> run_report(const LoopConfig& config, const LoopResult& result) {
  const int delta = config.perception.granularity_deg;
  std::vector<ReportFile> files;
  for (const PlanRecord& p : result.plans) {
    const std::string suffix = p.replan == 0 ? "" : "-" + std::to_string(p.replan);
    files.push_back({"plan" + suffix + ".txt", p.plan_ipc});
    files.push_back({"targets" + suffix + ".json", robot::write_targets(p.targets, "baxter")});
    if (p.trajectory) {
      files.push_back({"trajectory" + suffix + ".json", robot::write_trajectory_json(*p.trajectory, "baxter")});
      files.push_back({"trajectory" + suffix + ".csv", robot::write_trajectory_csv(*p.trajectory)});
      files.push_back({"trajectory" + suffix + ".svg",
                       robot::write_trajectory_svg(*p.trajectory, config.object.name + ", plan " +
                                                                      std::to_string(p.replan) + ": joint positions")});
    }
  }
  std::string log;
  for (const LogEntry& e : result.log) log += log_line(e, delta) + "\n";
  files.push_back({"log.jsonl", log});
  std::vector<StoryboardPanel> panels = executed_panels(result, delta);
  if (config.collision_geometry) add_footprints(panels, config, result);
  files.push_back({"storyboard.svg", storyboard_svg(config.object.object, panels, degrees_of(config.goal_steps, delta),
                                                    config.object.name + ": " + std::to_string(result.log.size()) +
                                                        " steps, " + std::to_string(result.replans) + " replans")});
  const json summary{{"goal_reached", result.goal_reached},
                     {"reason", result.reason},
                     {"replans", result.replans},
                     {"executed_steps", result.log.size()},
                     {"looked_again", result.looked_again},
                     {"initial", degrees_text(result.initial_steps, delta)},
                     {"goal", degrees_text(config.goal_steps, delta)},
                     {"final", degrees_text(result.final_steps, delta)},
                     {"first_plan_length", result.plans.empty() ? 0 : result.plans[0].steps.size()},
                     {"first_plan_optimal_length", result.plans.empty() ? 0 : result.plans[0].optimal_length}};
  files.push_back({"summary.json", summary.dump(2) + "\n"});
  return files;
}

}  // namespace artiplan::pipeline
