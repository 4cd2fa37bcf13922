#include "artiplan/perception/corner_refinement.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "artiplan/perception/tag_pose.hpp"
#include "lens.hpp"

namespace artiplan::perception {
namespace {

constexpr int kParams = 11;  // homography g0..g7 (g8 = 1), black, contrast, blur sigma (cells)
using NormalMatrix = cv::Matx<double, kParams, kParams>;
using Vector = cv::Vec<double, kParams>;

// A tag's cells in tag coordinates: units of one cell, origin at the centre, x to the right and y down as drawn.
struct Pattern {
  int total = 0;            // cells across the tag image
  double half_black = 0;    // half the black square's edge, cells: the detected corners are at (±, ±) of it
  std::vector<bool> black;  // total × total, row 0 at the top
  [[nodiscard]] bool is_black(int row, int column) const {
    return row >= 0 && column >= 0 && row < total && column < total &&
           black[static_cast<std::size_t>(row * total + column)];
  }
};

Pattern pattern_of(const std::string& family, int id, const TagFamilyInfo& info) {
  const cv::Mat bits = tag_image(family, id);
  Pattern p;
  p.total = info.total_width;
  p.half_black = info.width_at_border / 2.0;
  p.black.resize(static_cast<std::size_t>(p.total * p.total));
  for (int r = 0; r < p.total; ++r)
    for (int c = 0; c < p.total; ++c)
      p.black[static_cast<std::size_t>(r * p.total + c)] = bits.at<std::uint8_t>(r, c) < 128;
  return p;
}

// The tag coordinates of the detector's corners, in its order (bottom-left, bottom-right, top-right, top-left).
std::array<cv::Point2d, 4> corner_cells(const Pattern& p) {
  const double h = p.half_black;
  return {cv::Point2d{-h, h}, cv::Point2d{h, h}, cv::Point2d{h, -h}, cv::Point2d{-h, -h}};
}

// The cells of one row (or column) near a point, blurred by a Gaussian of sigma: each cell's weight at the point and
// the weight's derivatives with respect to the point's coordinate and to sigma. Neighbouring cells share their
// boundaries, so each boundary's erf and density are computed once.
constexpr int kMaxReach = 4;  // cells either side of the point's own; sigma is kept under 0.75 cells

struct Profiles {
  double value[2 * kMaxReach + 1], d_point[2 * kMaxReach + 1], d_sigma[2 * kMaxReach + 1];
};

void cell_profiles(double first_boundary, int cells, double sigma, Profiles& out) {
  const double scale = 1.0 / (std::sqrt(2.0) * sigma);
  const double density = std::sqrt(2.0 / std::numbers::pi) / sigma;  // d/du erf(u / (sqrt(2) sigma))
  double u0 = first_boundary, e0 = std::erf(u0 * scale), g0 = density * std::exp(-u0 * u0 * scale * scale);
  for (int k = 0; k < cells; ++k) {
    const double u1 = u0 + 1, e1 = std::erf(u1 * scale), g1 = density * std::exp(-u1 * u1 * scale * scale);
    out.value[k] = 0.5 * (e1 - e0);
    out.d_point[k] = -0.5 * (g1 - g0);
    out.d_sigma[k] = 0.5 * (-u1 * g1 + u0 * g0) / sigma;
    u0 = u1, e0 = e1, g0 = g1;
  }
}

// The blurred pattern (0 black, 1 white, white outside the tag) at tag point t, with its derivatives.
struct TemplateValue {
  double value = 1, d_x = 0, d_y = 0, d_sigma = 0;
};

TemplateValue blurred_pattern(const Pattern& p, double tx, double ty, double sigma) {
  // Cells further than 4.5 sigma from the point weigh under 1e-5: left out.
  const int reach = std::clamp(static_cast<int>(std::ceil(4.5 * sigma)), 1, kMaxReach), cells = 2 * reach + 1;
  const double half = p.total / 2.0;
  const int column0 = static_cast<int>(std::floor(tx + half)) - reach;
  const int row0 = static_cast<int>(std::floor(ty + half)) - reach;
  Profiles across, down;
  cell_profiles(column0 - half - tx, cells, sigma, across);
  cell_profiles(row0 - half - ty, cells, sigma, down);
  TemplateValue t;
  for (int r = 0; r < cells; ++r)
    for (int c = 0; c < cells; ++c) {
      if (!p.is_black(row0 + r, column0 + c)) continue;
      t.value -= across.value[c] * down.value[r];
      t.d_x -= across.d_point[c] * down.value[r];
      t.d_y -= across.value[c] * down.d_point[r];
      t.d_sigma -= across.d_sigma[c] * down.value[r] + across.value[c] * down.d_sigma[r];
    }
  return t;
}

// A raw image pixel over the tag: its undistorted position (scaled, centred on the tag) and its grey level.
struct Sample {
  double x, y, grey;
};

// Normalises ideal pixel positions around the tag so the homography's entries are of order one.
struct Frame {
  cv::Point2d origin;
  double scale = 1;
  [[nodiscard]] cv::Point2d to_local(const cv::Point2d& ideal) const { return (ideal - origin) / scale; }
  [[nodiscard]] cv::Point2d to_ideal(const cv::Point2d& local) const { return origin + local * scale; }
};

cv::Point2d apply(const double* g, double x, double y) {
  const double w = g[6] * x + g[7] * y + 1;
  return {(g[0] * x + g[1] * y + g[2]) / w, (g[3] * x + g[4] * y + g[5]) / w};
}

cv::Point2d apply(const cv::Matx33d& m, double x, double y) {
  const double w = m(2, 0) * x + m(2, 1) * y + m(2, 2);
  return {(m(0, 0) * x + m(0, 1) * y + m(0, 2)) / w, (m(1, 0) * x + m(1, 1) * y + m(1, 2)) / w};
}

// Sum of squared residuals at q and, when asked for, the Gauss–Newton normal equations.
double evaluate(const std::vector<Sample>& samples, const Pattern& p, const Vector& q, NormalMatrix* normal,
                Vector* gradient) {
  if (normal) *normal = NormalMatrix::zeros(), *gradient = Vector::all(0);
  double cost = 0;
  const double black = q[8], contrast = q[9], sigma = q[10];
  for (const Sample& s : samples) {
    const double w = q[6] * s.x + q[7] * s.y + 1;
    const double tx = (q[0] * s.x + q[1] * s.y + q[2]) / w, ty = (q[3] * s.x + q[4] * s.y + q[5]) / w;
    const TemplateValue t = blurred_pattern(p, tx, ty, sigma);
    const double residual = black + contrast * t.value - s.grey;
    cost += residual * residual;
    if (!normal) continue;
    const double ax = contrast * t.d_x / w, ay = contrast * t.d_y / w;
    const double ap = -(ax * tx + ay * ty);
    const double j[kParams] = {
        ax * s.x, ax * s.y, ax, ay * s.x, ay * s.y, ay, ap * s.x, ap * s.y, 1.0, t.value, contrast * t.d_sigma};
    for (int a = 0; a < kParams; ++a) {
      (*gradient)[a] += j[a] * residual;
      for (int b = a; b < kParams; ++b) (*normal)(a, b) += j[a] * j[b];
    }
  }
  if (normal)
    for (int a = 0; a < kParams; ++a)
      for (int b = 0; b < a; ++b) (*normal)(a, b) = (*normal)(b, a);
  return cost;
}

bool admissible(const Vector& q) {
  return q[10] > 0.02 && q[10] < 0.75 && q[9] > 0;
}

// Levenberg–Marquardt with Marquardt's diagonal scaling over the eleven parameters.
Vector fit(const std::vector<Sample>& samples, const Pattern& p, Vector q, int max_iterations) {
  NormalMatrix normal;
  Vector gradient;
  double cost = evaluate(samples, p, q, &normal, &gradient), lambda = 1e-3;
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    bool improved = false;
    for (int attempt = 0; attempt < 10 && !improved; ++attempt) {
      NormalMatrix damped = normal;
      for (int d = 0; d < kParams; ++d) damped(d, d) *= 1 + lambda;
      Vector step;
      if (!cv::solve(damped, -gradient, step, cv::DECOMP_CHOLESKY)) cv::solve(damped, -gradient, step, cv::DECOMP_SVD);
      const Vector trial = q + step;
      const double trial_cost = admissible(trial) ? evaluate(samples, p, trial, nullptr, nullptr) : cost * 2 + 1;
      if (trial_cost < cost) {
        improved = true;
        const double decrease = cost - trial_cost;
        q = trial;
        cost = trial_cost;
        lambda = std::max(lambda / 3, 1e-9);
        if (decrease < 1e-10 * cost) return q;
        cost = evaluate(samples, p, q, &normal, &gradient);
      } else {
        lambda *= 4;
      }
    }
    if (!improved) break;
  }
  return q;
}

cv::Mat grey_of(const cv::Mat& image) {
  if (image.type() == CV_8UC1) return image;
  cv::Mat grey;
  if (image.type() == CV_8UC3)
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  else if (image.type() == CV_8UC4)
    cv::cvtColor(image, grey, cv::COLOR_BGRA2GRAY);
  else
    throw std::invalid_argument("the image must be 8-bit grayscale or colour");
  return grey;
}

// Raw pixel <-> ideal (undistorted) pixel through the camera's lens model.
cv::Point2d ideal_of_raw(const CameraDescription& camera, const cv::Point2d& raw, bool& ok) {
  ok = true;
  if (!camera.has_distortion()) return raw;
  const auto ideal =
      undistort_exactly(camera.distortion, {(raw.x - camera.cx) / camera.fx, (raw.y - camera.cy) / camera.fy});
  if (!ideal) {
    ok = false;
    return raw;
  }
  return {camera.fx * (*ideal)[0] + camera.cx, camera.fy * (*ideal)[1] + camera.cy};
}

cv::Point2d raw_of_ideal(const CameraDescription& camera, const cv::Point2d& ideal) {
  if (!camera.has_distortion()) return ideal;
  const cv::Vec2d d =
      distort(camera.distortion, {(ideal.x - camera.cx) / camera.fx, (ideal.y - camera.cy) / camera.fy});
  return {camera.fx * d[0] + camera.cx, camera.fy * d[1] + camera.cy};
}

CornerFit refine_one(const cv::Mat& grey, const Pattern& p, const CameraDescription& camera, TagDetection& detection,
                     const CornerRefinementOptions& options) {
  CornerFit result;
  const std::array<cv::Point2d, 4> ideal = undistorted_corners(detection, camera);
  const std::array<cv::Point2d, 4> cells = corner_cells(p);
  Frame frame;
  frame.origin = (ideal[0] + ideal[1] + ideal[2] + ideal[3]) / 4;
  double side_px = 0;
  for (int i = 0; i < 4; ++i) side_px += cv::norm(ideal[i] - ideal[(i + 1) % 4]) / 4;
  if (!(side_px > 4)) return result;
  frame.scale = side_px / 2;

  // The homography from local ideal positions to tag cells, through the detector's corners.
  std::vector<cv::Point2f> from, to;
  for (int i = 0; i < 4; ++i) {
    const cv::Point2d local = frame.to_local(ideal[i]);
    from.emplace_back(static_cast<float>(local.x), static_cast<float>(local.y));
    to.emplace_back(static_cast<float>(cells[i].x), static_cast<float>(cells[i].y));
  }
  const cv::Matx33d h(cv::getPerspectiveTransform(from, to, cv::DECOMP_SVD));
  if (std::abs(h(2, 2)) < 1e-12) return result;
  Vector q;
  for (int i = 0; i < 8; ++i) q[i] = h(i / 3, i % 3) / h(2, 2);

  // The raw pixels over the tag and half a cell of its white surround; a tag touching the image border is left.
  const double reach = p.total / 2.0 + 0.5;
  const cv::Matx33d inverse = cv::Matx33d(q[0], q[1], q[2], q[3], q[4], q[5], q[6], q[7], 1).inv();
  double min_x = 1e9, min_y = 1e9, max_x = -1e9, max_y = -1e9;
  for (const auto& [cx, cy] : {std::pair{-reach, -reach}, {reach, -reach}, {reach, reach}, {-reach, reach}}) {
    const cv::Point2d local = apply(inverse, cx, cy);
    if (!std::isfinite(local.x) || !std::isfinite(local.y)) return result;
    const cv::Point2d raw = raw_of_ideal(camera, frame.to_ideal(local));
    min_x = std::min(min_x, raw.x), max_x = std::max(max_x, raw.x);
    min_y = std::min(min_y, raw.y), max_y = std::max(max_y, raw.y);
  }
  const int x0 = static_cast<int>(std::floor(min_x)) - 1, x1 = static_cast<int>(std::ceil(max_x)) + 1;
  const int y0 = static_cast<int>(std::floor(min_y)) - 1, y1 = static_cast<int>(std::ceil(max_y)) + 1;
  if (x0 < 0 || y0 < 0 || x1 >= grey.cols || y1 >= grey.rows) return result;
  std::vector<Sample> samples;
  samples.reserve(static_cast<std::size_t>((x1 - x0 + 1) * (y1 - y0 + 1)));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      bool ok = true;
      const cv::Point2d local = frame.to_local(ideal_of_raw(camera, {double(x), double(y)}, ok));
      if (!ok) continue;
      const cv::Point2d t = apply(q.val, local.x, local.y);
      if (std::abs(t.x) > reach || std::abs(t.y) > reach) continue;
      samples.push_back({local.x, local.y, static_cast<double>(grey.at<std::uint8_t>(y, x))});
    }
  if (samples.size() < 64) return result;

  // Start: blur of 0.7 px, black and contrast by linear regression on the blurred pattern.
  const double cell_px = side_px / (2 * p.half_black);
  q[10] = std::clamp(0.7 / cell_px, 0.05, 0.5);
  double s_t = 0, s_tt = 0, s_g = 0, s_tg = 0;
  for (const Sample& s : samples) {
    const cv::Point2d t = apply(q.val, s.x, s.y);
    const double v = blurred_pattern(p, t.x, t.y, q[10]).value;
    s_t += v, s_tt += v * v, s_g += s.grey, s_tg += v * s.grey;
  }
  const double n = static_cast<double>(samples.size()), det = n * s_tt - s_t * s_t;
  if (!(det > 1e-9 * n * n)) return result;
  q[9] = (n * s_tg - s_t * s_g) / det;
  q[8] = (s_g - q[9] * s_t) / n;
  if (!admissible(q)) return result;

  const Vector fitted = fit(samples, p, q, options.max_iterations);
  const double cost = evaluate(samples, p, fitted, nullptr, nullptr);
  result.rms_grey = std::sqrt(cost / n);
  result.contrast = fitted[9];
  result.blur_px = fitted[10] * cell_px;

  const cv::Matx33d back =
      cv::Matx33d(fitted[0], fitted[1], fitted[2], fitted[3], fitted[4], fitted[5], fitted[6], fitted[7], 1).inv();
  std::array<cv::Point2d, 4> corners;
  for (int i = 0; i < 4; ++i) {
    corners[i] = raw_of_ideal(camera, frame.to_ideal(apply(back, cells[i].x, cells[i].y)));
    result.shift_px = std::max(result.shift_px, cv::norm(corners[i] - detection.corners[i]));
  }
  if (!std::isfinite(result.shift_px) || result.shift_px > options.max_shift_px) return result;
  detection.corners = corners;
  detection.centre = raw_of_ideal(camera, frame.to_ideal(apply(back, 0, 0)));
  result.refined = true;
  return result;
}

}  // namespace

std::vector<CornerFit> refine_tag_corners(const cv::Mat& image, const std::string& family,
                                          const CameraDescription& camera, std::vector<TagDetection>& detections,
                                          const CornerRefinementOptions& options) {
  const cv::Mat grey = grey_of(image);
  const TagFamilyInfo info = tag_family_info(family);
  std::vector<CornerFit> fits;
  fits.reserve(detections.size());
  for (TagDetection& detection : detections)
    fits.push_back(refine_one(grey, pattern_of(family, detection.id, info), camera, detection, options));
  return fits;
}

}  // namespace artiplan::perception
