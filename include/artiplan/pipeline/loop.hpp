#pragma once
// The robot architecture of the seed paper (Sec. 2.1) as one call: perceive the scene → build the initial state
// in the chosen model → plan → validate → decode → joint targets → execute a step → perceive again → compare what
// is seen with what the plan expects → go on if they agree, replan from what is seen if not → until the goal is
// seen, or abort after a bounded number of replans.

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "artiplan/articulated/decoding.hpp"
#include "artiplan/articulated/object_file.hpp"
#include "artiplan/perception/perceive.hpp"
#include "artiplan/pipeline/executor.hpp"
#include "artiplan/planner.hpp"
#include "artiplan/robot/collision.hpp"
#include "artiplan/robot/motion.hpp"
#include "artiplan/robot/targets.hpp"
#include "artiplan/search/search.hpp"

namespace artiplan::pipeline {

/// What ends a run early, other than perception errors (perception::PerceptionError propagates as it is).
class LoopError : public std::runtime_error {
 public:
  enum class Kind {
    bad_input,     ///< inconsistent configuration (goal of the wrong size, granularity, domain file)
    no_plan,       ///< the planner found no plan (unsolvable, limits, unsupported): see search_status
    invalid_plan,  ///< the validator rejected a plan (a planner bug: never expected)
    unreachable,   ///< a step of the plan cannot be reached by any arm assignment
  };
  LoopError(Kind kind, const std::string& message, search::Status status = search::Status::solved)
      : std::runtime_error(message), kind_(kind), search_status_(status) {}
  [[nodiscard]] Kind kind() const { return kind_; }
  [[nodiscard]] search::Status search_status() const { return search_status_; }
  /// The outcome code (artiplan/outcome.hpp) of this error.
  [[nodiscard]] Code code() const {
    switch (kind_) {
      case Kind::bad_input:
        return Code::bad_input;
      case Kind::no_plan:
        return code_of(search_status_);
      case Kind::invalid_plan:
        return Code::internal;
      case Kind::unreachable:
        return Code::unreachable;
    }
    return Code::internal;
  }

 private:
  Kind kind_;
  search::Status search_status_;
};

struct LoopConfig {
  articulated::ObjectDescription object;
  perception::CameraDescription camera;
  perception::PerceptionOptions perception;  ///< model and granularity are taken from here
  std::vector<int> goal_steps;               ///< absolute orientations of l1..ln in steps of δ
  robot::Scene scene;
  std::vector<robot::Arm> arms;  ///< from robot::make_arms
  robot::TargetOptions targets;
  /// The robot's collision shapes (robot::load_collision_geometry). With them the storyboard draws the arms'
  /// footprints; with `plan_motions` too, every plan's motions are planned and checked (robot::plan_motions:
  /// collision-free waypoints and segments, transits, one timed trajectory) and a plan whose motions cannot be made
  /// is refused as unreachable.
  std::optional<robot::CollisionGeometry> collision_geometry;
  bool plan_motions = false;
  /// With plan_motions: the planner asks the arms (pipeline::arm_pruner), so that it returns only plans whose every
  /// rotation some arm assignment can execute, free of collisions along the arc; without it, plans are made for the
  /// object alone and a plan the arms cannot execute is refused afterwards.
  bool ask_arms = true;
  search::SearchOptions search;
  std::string domains_directory;  ///< where domains/articulated/*.pddl are
  /// The reading of the first image when the caller has already made it; run_loop then starts from it instead of
  /// capturing and perceiving a first image itself.
  std::optional<perception::Perception> first_perception;
  /// Images fused into one reading each time the loop looks (perception::perceive_frames: the median per link, a
  /// link whose readings disagree refused as unstable).
  std::size_t frames_per_look = 1;
  /// How often the loop looks again when a reading fails for an expected, passing reason: tags hidden behind a
  /// gripper (perception::IssueKind::tag_occluded) or a link whose readings disagree (unstable_link).
  std::size_t look_again = 2;
  std::size_t max_replans = 3;
  std::size_t max_steps = 1000;  ///< executed steps, all plans together (a safety net)
  /// Plan only through configurations where the object does not lie on itself (a search pruner).
  bool collision_free = true;
  double link_clearance_m = 0.02;  ///< half a link's width, for the collision test
  /// Where the object may go on the table (table frame, metres): seen by the camera and within the arms' reach.
  /// Plans keep every joint and the free end inside it. Empty (min > max): anywhere.
  struct Workspace {
    double min_x = 1, max_x = -1, min_y = 1, max_y = -1;
    [[nodiscard]] bool bounded() const { return min_x <= max_x && min_y <= max_y; }
    [[nodiscard]] bool contains(double x, double y) const {
      return !bounded() || (x >= min_x && x <= max_x && y >= min_y && y <= max_y);
    }
  } workspace;
};

/// One plan made during the run (the first, then one per replan).
struct PlanRecord {
  std::size_t replan = 0;       ///< 0 for the first plan
  std::vector<int> from_steps;  ///< the perceived configuration it starts from (absolute steps)
  std::string problem_pddl;
  std::string plan_ipc;
  std::vector<articulated::DecodedStep> steps;
  robot::TargetsResult targets;
  std::optional<robot::Trajectory> trajectory;  ///< with LoopConfig::plan_motions: both arms, timed
  std::size_t optimal_length = 0;
  std::string engine;
  search::Statistics statistics;
};

/// One executed step, as the execution log records it.
struct LogEntry {
  std::size_t step = 0;              ///< executed steps so far, from 1
  std::size_t plan = 0;              ///< index into LoopResult::plans
  std::string action;                ///< "(increase-angle l1 l2 j2 d0 d90)"
  std::vector<int> expected_steps;   ///< what the plan expects after the step
  std::vector<int> perceived_steps;  ///< what the camera shows after it
  bool agrees = true;
  bool replanned = false;  ///< a replan followed this step
};

struct LoopResult {
  bool goal_reached = false;
  std::string reason;  ///< why not, when not
  std::size_t replans = 0;
  std::vector<int> initial_steps;  ///< perceived at the start
  std::vector<int> final_steps;    ///< perceived at the end
  std::vector<PlanRecord> plans;
  std::vector<LogEntry> log;
  std::size_t looked_again = 0;  ///< readings repeated after an occlusion or an unstable link
};

/// Progress of a run (all calls on the caller's thread; the default does nothing).
class LoopObserver {
 public:
  virtual ~LoopObserver() = default;
  virtual void on_perceived(const perception::Perception& /*perception*/, std::size_t /*after_step*/) {}
  virtual void on_plan(const PlanRecord& /*plan*/) {}
  virtual void on_step(const LogEntry& /*entry*/) {}
};

/// Runs the loop with `executor` until the goal is seen or the run is aborted (goal_reached false, with the
/// reason). Throws perception::PerceptionError when an image cannot be read, LoopError for the rest.
LoopResult run_loop(const LoopConfig& config, Executor& executor, LoopObserver* observer = nullptr);

/// Absolute orientations in degrees → steps of δ (nearest multiple, wrapped to [0, 360/δ)).
std::vector<int> to_steps(const std::vector<double>& absolute_deg, int granularity_deg);

}  // namespace artiplan::pipeline
