#pragma once
// Who carries out the plan: the loop hands each step to an Executor and asks it for the next camera image. The
// bundled SimulatedExecutor applies rotations to a world model of the object and renders the image; a real robot
// driver (a ROS node, say) implements the same two calls.

#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "artiplan/articulated/decoding.hpp"
#include "artiplan/articulated/object_file.hpp"
#include "artiplan/perception/camera.hpp"
#include "artiplan/perception/render.hpp"

namespace artiplan::pipeline {

class Executor {
 public:
  virtual ~Executor() = default;
  /// Carries out one plan step (the physical rotation; `step_number` counts executed steps from 1).
  virtual void execute(const articulated::DecodedStep& step, std::size_t step_number) = 0;
  /// The camera image of the scene as it is now.
  virtual cv::Mat capture() = 0;
  /// The links (1-based) a gripper holds while capture() is taken: their tags may be hidden, which perception then
  /// reports as an expected occlusion rather than a missing tag. None by default.
  [[nodiscard]] virtual std::vector<std::size_t> held_links() const { return {}; }
};

/// A link knocked out of place after a given executed step: joint `link` turns by `degrees` (the part of the chain
/// from that link on turns with it), as if someone bumped the object.
struct Disturbance {
  std::size_t after_step = 1;
  std::size_t link = 1;
  double degrees = 0;
};

struct SimulatorOptions {
  double actuation_sigma_deg = 0;  ///< Gaussian error on every executed rotation
  std::vector<Disturbance> disturbances;
  perception::RenderOptions render;
  std::uint64_t seed = 7;
  /// When not empty, the first capture() returns this image (a real photo or a rendered start scene) instead of
  /// rendering the world model.
  cv::Mat first_image;
};

/// The object's true configuration (continuous angles), changed by executed rotations and disturbances, seen
/// through the camera by the synthetic renderer.
class SimulatedExecutor : public Executor {
 public:
  SimulatedExecutor(articulated::ObjectDescription object, perception::CameraDescription camera,
                    std::vector<double> initial_absolute_deg, SimulatorOptions options = {});
  void execute(const articulated::DecodedStep& step, std::size_t step_number) override;
  cv::Mat capture() override;
  /// The true absolute orientations now (degrees).
  [[nodiscard]] const std::vector<double>& world() const { return world_; }

 private:
  articulated::ObjectDescription object_;
  perception::CameraDescription camera_;
  std::vector<double> world_;
  SimulatorOptions options_;
  std::uint64_t noise_state_;
  std::size_t captures_ = 0;
};

}  // namespace artiplan::pipeline
