#include "artiplan/articulated/generator.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "artiplan/articulated/decoding.hpp"

namespace artiplan::articulated {

namespace {

constexpr std::size_t max_basic_joints = 100000;
// n(n-1) affected facts: 1000 joints already make a 26 MB problem file.
constexpr std::size_t max_conditional_joints = 1000;

std::vector<int> draw_configuration(const GeneratorOptions& options, int per_turn, Random& random) {
  std::vector<int> steps(options.joints);
  const double sigma_steps = options.sigma_deg / options.granularity_deg;
  for (int& s : steps) {
    long long k = options.distribution == Distribution::uniform
                      ? static_cast<long long>(random.below(static_cast<std::uint64_t>(per_turn)))
                      : std::llround(random.normal() * sigma_steps);
    k %= per_turn;
    s = static_cast<int>(k < 0 ? k + per_turn : k);
  }
  return steps;
}

void append_configuration(std::ostringstream& out, const char* label, const std::vector<int>& steps, int delta) {
  out << label << " (deg, l1..ln):";
  for (std::size_t i = 0; i < steps.size(); ++i) {
    if (i > 0 && i % 25 == 0) out << "\n   ";
    out << ' ' << steps[i] * delta;
  }
  out << '\n';
}

}  // namespace

ProblemSpec generate_spec(const GeneratorOptions& options) {
  const int per_turn = steps_per_turn(options.granularity_deg);
  const std::string model_name = options.variant ? to_string(*options.variant) : to_string(options.model);
  const std::size_t limit =
      options.model == Model::basic && !options.variant ? max_basic_joints : max_conditional_joints;
  if (options.joints < 1 || options.joints > limit)
    throw std::invalid_argument(std::string("--joints must be between 1 and ") + std::to_string(limit) + " for the " +
                                model_name + " model, got " + std::to_string(options.joints));
  if (!(options.sigma_deg > 0) || !std::isfinite(options.sigma_deg))
    throw std::invalid_argument("the normal distribution's sigma must be a positive number of degrees");

  Random random(options.seed);
  ProblemSpec spec;
  spec.joints = options.joints;
  spec.granularity_deg = options.granularity_deg;
  spec.initial_steps = options.initial == InitialShape::straight ? std::vector<int>(options.joints, 0)
                                                                 : draw_configuration(options, per_turn, random);
  spec.goal_steps = draw_configuration(options, per_turn, random);

  std::ostringstream name;
  name << "articulated-" << model_name << '-' << options.joints << "j-" << options.granularity_deg << "deg-s"
       << options.seed;
  spec.name = name.str();

  std::vector<double> initial_deg(spec.joints), goal_deg(spec.joints);
  for (std::size_t i = 0; i < spec.joints; ++i) {
    initial_deg[i] = spec.initial_steps[i] * options.granularity_deg;
    goal_deg[i] = spec.goal_steps[i] * options.granularity_deg;
  }
  const std::size_t optimum = optimal_plan_length(initial_deg, goal_deg, options.granularity_deg);

  const bool normal = options.distribution == Distribution::normal;
  std::ostringstream header;
  header << "Articulated object, " << model_name << " model: " << options.joints << " joints at "
         << options.granularity_deg << " deg (" << per_turn << " orientations).\n";
  header << "plan-solve generate --model " << model_name << " --joints " << options.joints << " --granularity "
         << options.granularity_deg << " --seed " << options.seed << " --init "
         << (options.initial == InitialShape::straight ? "straight" : "random") << " --distribution "
         << (normal ? "normal" : "uniform");
  if (normal) header << " --sigma " << options.sigma_deg;
  header << '\n';
  append_configuration(header, "initial orientations", spec.initial_steps, options.granularity_deg);
  append_configuration(header, "goal orientations", spec.goal_steps, options.granularity_deg);
  // Rotating either side of a joint can turn two joints' relative angles in one step: the downstream-only
  // optimum is then an upper bound.
  header << (options.variant ? "plan length with downstream rotations only (an upper bound on the optimum): "
                             : "optimal plan length: ")
         << optimum << '\n';
  spec.header_comment = header.str();
  return spec;
}

std::string generate_problem(const GeneratorOptions& options) {
  if (options.variant) return encode_problem(*options.variant, generate_spec(options));
  return encode_problem(options.model, generate_spec(options));
}

}  // namespace artiplan::articulated
