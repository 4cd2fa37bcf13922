#pragma once
// Articulated-object problems in the two bundled models, written here (the tests link the core only), with
// their closed-form optimal plan length.

#include <random>
#include <string>
#include <vector>

namespace artiplan::testing {

struct ArticulatedProblem {
  std::string text;
  int optimal_length = 0;
};

/// Absolute link orientations in steps of `granularity` degrees; `conditional` selects the model (in the basic
/// model the problem states relative joint angles).
inline ArticulatedProblem articulated_problem(bool conditional, const std::vector<int>& initial,
                                              const std::vector<int>& goal, int granularity) {
  const int steps = 360 / granularity;
  const std::size_t n = initial.size();
  auto angle = [&](int k) { return "d" + std::to_string(((k % steps) + steps) % steps * granularity); };
  std::string text = "(define (problem generated)\n  (:domain " +
                     std::string(conditional ? "articulated-conditional" : "articulated-basic") + ")\n  (:objects";
  for (std::size_t i = 0; i <= n; ++i) text += " l" + std::to_string(i);
  text += " - link";
  for (std::size_t i = 1; i <= n; ++i) text += " j" + std::to_string(i);
  text += " - joint";
  for (int k = 0; k < steps; ++k) text += " " + angle(k);
  text += " - angle)\n  (:init";
  for (std::size_t i = 1; i <= n; ++i)
    text += " (connected j" + std::to_string(i) + " l" + std::to_string(i - 1) + ") (connected j" +
            std::to_string(i) + " l" + std::to_string(i) + ")";
  for (int k = 0; k < steps; ++k) text += " (angle-before " + angle(k) + " " + angle(k + 1) + ")";
  if (conditional)
    for (std::size_t i = 1; i <= n; ++i)
      for (std::size_t k = i + 1; k <= n; ++k)
        for (std::size_t l : {i, i - 1})
          text += " (affected j" + std::to_string(k) + " l" + std::to_string(l) + " j" + std::to_string(i) + ")";
  auto relative = [&](const std::vector<int>& absolute, std::size_t i) {
    return absolute[i] - (i == 0 ? 0 : absolute[i - 1]);
  };
  auto value = [&](const std::vector<int>& absolute, std::size_t i) {
    return conditional ? absolute[i] : relative(absolute, i);
  };
  for (std::size_t i = 0; i < n; ++i) text += " (angle-joint " + angle(value(initial, i)) + " j" + std::to_string(i + 1) + ")";
  text += ")\n  (:goal (and";
  for (std::size_t i = 0; i < n; ++i) text += " (angle-joint " + angle(value(goal, i)) + " j" + std::to_string(i + 1) + ")";
  text += ")))\n";
  int optimal = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const int d = (((relative(goal, i) - relative(initial, i)) % steps) + steps) % steps;
    optimal += std::min(d, steps - d);
  }
  return {text, optimal};
}

inline ArticulatedProblem random_articulated_problem(bool conditional, std::size_t joints, int granularity,
                                                     unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> pick(0, 360 / granularity - 1);
  std::vector<int> initial(joints), goal(joints);
  for (int& v : initial) v = pick(rng);
  for (int& v : goal) v = pick(rng);
  return articulated_problem(conditional, initial, goal, granularity);
}

}  // namespace artiplan::testing
