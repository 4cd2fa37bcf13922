#pragma once
// OpenCV's lens model (k1, k2, p1, p2, k3) on normalised image coordinates, forward and inverted exactly: shared by
// the renderer (which draws through the inverse) and the corner refinement (which models the tag in the raw image).

#include <array>
#include <opencv2/core.hpp>
#include <optional>

namespace artiplan::perception {

/// Ideal to distorted normalised coordinates, with the Jacobian when asked for.
inline cv::Vec2d distort(const std::array<double, 5>& d, const cv::Vec2d& p, cv::Matx22d* jacobian = nullptr) {
  const double x = p[0], y = p[1], r2 = x * x + y * y;
  const double radial = 1 + r2 * (d[0] + r2 * (d[1] + r2 * d[4]));
  const double slope = d[0] + r2 * (2 * d[1] + 3 * r2 * d[4]);  // d(radial)/d(r2)
  if (jacobian)
    *jacobian = cv::Matx22d(
        radial + 2 * x * x * slope + 2 * d[2] * y + 6 * d[3] * x, 2 * x * y * slope + 2 * d[2] * x + 2 * d[3] * y,
        2 * x * y * slope + 2 * d[2] * x + 2 * d[3] * y, radial + 2 * y * y * slope + 6 * d[2] * y + 2 * d[3] * x);
  return {x * radial + 2 * d[2] * x * y + d[3] * (r2 + 2 * x * x),
          y * radial + d[2] * (r2 + 2 * y * y) + 2 * d[3] * x * y};
}

/// The ideal normalised point that the lens maps onto `distorted`, by Newton's method on the forward model (exact
/// to 1e-12, unlike a few fixed-point steps); nullopt where the model folds over (no ray reaches that point).
inline std::optional<cv::Vec2d> undistort_exactly(const std::array<double, 5>& d, const cv::Vec2d& distorted) {
  cv::Vec2d p = distorted;
  for (int iteration = 0; iteration < 50; ++iteration) {
    cv::Matx22d j;
    const cv::Vec2d error = distort(d, p, &j) - distorted;
    if (cv::norm(error) < 1e-13) return cv::determinant(j) > 0 ? std::optional<cv::Vec2d>(p) : std::nullopt;
    if (cv::determinant(j) <= 1e-9) return std::nullopt;
    p -= j.inv() * error;
  }
  return std::nullopt;
}

}  // namespace artiplan::perception
