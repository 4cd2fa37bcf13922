#pragma once
// A storyboard: one SVG sheet that draws the object before every step, with the rotated joint, the direction of
// the turn and the two grasp points (holding hand on the still side, turning hand on the moving side) marked, and
// the final configuration next to the goal — so a person sees the plan at a glance.

#include <string>
#include <vector>

#include "artiplan/articulated/decoding.hpp"
#include "artiplan/articulated/object.hpp"
#include "artiplan/robot/collision.hpp"
#include "artiplan/robot/targets.hpp"

namespace artiplan::pipeline {

/// One arm seen from above: the outline (convex, table frame, metres) of each of its collision shapes.
struct ArmFootprint {
  std::string arm;
  bool holds = false;  ///< drawn in the holding colour, else the turning colour
  std::vector<std::vector<articulated::Point2>> outlines;
};

struct StoryboardPanel {
  std::string title;                 ///< e.g. "step 3: j4 +90°"
  std::vector<double> absolute_deg;  ///< the configuration drawn
  std::size_t joint = 0;             ///< the joint about to turn (1-based), 0 for none
  int direction = 0;                 ///< +1 counter-clockwise, -1 clockwise
  bool replanned = false;            ///< drawn with a marker: a replan happened before this step
  std::vector<ArmFootprint> arms;    ///< the arms at the step's grasp, from above (may be empty)
};

/// Panels for a plan: its steps from `initial_absolute`, then the configuration reached.
std::vector<StoryboardPanel> plan_panels(const std::vector<double>& initial_absolute,
                                         const std::vector<articulated::DecodedStep>& steps);

/// Adds to each step's panel (panels[k] for targets.steps[k]) both arms' footprints at the grasp: the holder at its
/// hold and the rotating arm at its grasp waypoint, projected onto the table from above. `checker` places the
/// shapes (its arms are the targets' arms, in the same order).
void add_arm_footprints(std::vector<StoryboardPanel>& panels, const robot::TargetsResult& targets,
                        const robot::CollisionChecker& checker, const robot::Scene& scene);

/// The SVG text: panels in a grid, the goal configuration drawn faintly in every panel.
std::string storyboard_svg(const articulated::ArticulatedObject& object, const std::vector<StoryboardPanel>& panels,
                           const std::vector<double>& goal_absolute, const std::string& caption);

}  // namespace artiplan::pipeline
