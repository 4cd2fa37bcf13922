#include <cmath>
#include <numbers>

#include "artiplan/articulated/generator.hpp"
#include "artiplan/pipeline/executor.hpp"

namespace artiplan::pipeline {

namespace {
// A standard normal sample from two uniform ones (Box–Muller), reproducible on every platform.
double gaussian(articulated::Random& random) {
  const double u1 = (static_cast<double>(random.next() >> 11) + 0.5) * 0x1.0p-53;
  const double u2 = (static_cast<double>(random.next() >> 11) + 0.5) * 0x1.0p-53;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}
}  // namespace

SimulatedExecutor::SimulatedExecutor(articulated::ObjectDescription object, perception::CameraDescription camera,
                                     std::vector<double> initial_absolute_deg, SimulatorOptions options)
    : object_(std::move(object)),
      camera_(std::move(camera)),
      world_(std::move(initial_absolute_deg)),
      options_(std::move(options)),
      noise_state_(options_.seed) {}

void SimulatedExecutor::execute(const articulated::DecodedStep& step, std::size_t step_number) {
  articulated::Rotation rotation = step.rotation;
  if (options_.actuation_sigma_deg > 0) {
    articulated::Random random(noise_state_++);
    rotation.angle_deg += options_.actuation_sigma_deg * gaussian(random);
  }
  world_ = articulated::apply_rotation(world_, rotation);
  for (const Disturbance& d : options_.disturbances) {
    if (d.after_step != step_number || d.link == 0 || d.link > world_.size()) continue;
    world_ = articulated::apply_rotation(world_,
                                         articulated::Rotation{d.link, d.degrees >= 0 ? +1 : -1, std::abs(d.degrees)});
  }
}

cv::Mat SimulatedExecutor::capture() {
  if (captures_ == 0 && !options_.first_image.empty()) {
    ++captures_;
    return options_.first_image.clone();
  }
  perception::RenderOptions render = options_.render;
  render.seed = options_.render.seed + captures_++;  // fresh sensor noise for every image
  return perception::render_scene(perception::make_scene(object_, world_, camera_), camera_, render);
}

}  // namespace artiplan::pipeline
