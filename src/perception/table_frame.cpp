#include "artiplan/perception/table_frame.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <opencv2/calib3d.hpp>
#include <set>
#include <sstream>

#include "artiplan/perception/errors.hpp"
#include "artiplan/perception/tag_pose.hpp"
#include "perception/text_format.hpp"

namespace artiplan::perception {
namespace {

double angle_deg(const cv::Vec3d& a, const cv::Vec3d& b) {
  return std::acos(std::clamp(a.dot(b) / (cv::norm(a) * cv::norm(b)), -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

std::string id_list(const std::vector<int>& ids) {
  std::string text;
  for (int id : ids) text += (text.empty() ? "" : ", ") + std::to_string(id);
  return text;
}

// A tag that may constrain the table: its detection, size, known place (reference tags) and pose solutions.
struct Evidence {
  const TagDetection* detection = nullptr;
  int id = -1;
  double size_m = 0;
  const PlacedTag* placed = nullptr;
  std::vector<TagPose3> solutions;  // the real alternatives only
  [[nodiscard]] bool reference() const { return placed != nullptr; }
};

// The tags agreeing with a table normal: each one's solution closest to it, if within the limit.
struct Hypothesis {
  cv::Vec3d normal;
  std::vector<std::size_t> inliers;
  std::vector<std::size_t> choice;  // per evidence: index of the closest solution
  double cost = 0;
};

Hypothesis support(const cv::Vec3d& normal, const std::vector<Evidence>& evidence, double limit_deg) {
  Hypothesis h;
  h.normal = normal;
  h.choice.assign(evidence.size(), 0);
  for (std::size_t i = 0; i < evidence.size(); ++i) {
    double best = 1e9;
    for (std::size_t k = 0; k < evidence[i].solutions.size(); ++k) {
      const double a = angle_deg(normal, table_normal_in_camera(evidence[i].solutions[k]));
      if (a < best) best = a, h.choice[i] = k;
    }
    if (best <= limit_deg) {
      h.inliers.push_back(i);
      h.cost += best * best;
    }
  }
  return h;
}

// Counts, re-centres the normal on the inliers' chosen solutions, counts again.
Hypothesis refined(const cv::Vec3d& seed, const std::vector<Evidence>& evidence, double limit_deg) {
  Hypothesis h = support(seed, evidence, limit_deg);
  for (int round = 0; round < 2 && !h.inliers.empty(); ++round) {
    cv::Vec3d sum(0, 0, 0);
    for (std::size_t i : h.inliers) sum += table_normal_in_camera(evidence[i].solutions[h.choice[i]]);
    h = support(cv::normalize(sum), evidence, limit_deg);
  }
  return h;
}

bool better(const Hypothesis& a, const Hypothesis& b) {
  return a.inliers.size() != b.inliers.size() ? a.inliers.size() > b.inliers.size() : a.cost < b.cost;
}

// The joint fit: the camera pose (Rodrigues vector, translation) and each plane tag's place on the table (x, y,
// heading) minimising all corners' reprojection errors; reference tags stay where they are placed.
class JointFit {
 public:
  JointFit(const CameraDescription& camera, std::vector<std::array<cv::Point2d, 4>> observed_references,
           std::vector<PlacedTag> references, std::vector<std::array<cv::Point2d, 4>> observed_plane,
           std::vector<double> plane_sizes)
      : camera_(camera),
        observed_references_(std::move(observed_references)),
        references_(std::move(references)),
        observed_plane_(std::move(observed_plane)),
        plane_sizes_(std::move(plane_sizes)) {}

  [[nodiscard]] int residual_count() const {
    return 8 * static_cast<int>(observed_references_.size() + observed_plane_.size());
  }

  void residuals(const double* p, double* out) const {
    const cv::Matx33d rotation = rotation_of(p);
    const cv::Vec3d translation(p[3], p[4], p[5]);
    int k = 0;
    auto add = [&](const std::array<cv::Point3d, 4>& corners, const std::array<cv::Point2d, 4>& observed) {
      for (int i = 0; i < 4; ++i) {
        const cv::Vec3d q = rotation * cv::Vec3d(corners[i].x, corners[i].y, corners[i].z) + translation;
        const double z = std::max(q[2], 1e-6);
        out[k++] = camera_.fx * q[0] / z + camera_.cx - observed[i].x;
        out[k++] = camera_.fy * q[1] / z + camera_.cy - observed[i].y;
      }
    };
    for (std::size_t r = 0; r < references_.size(); ++r)
      add(placed_tag_corners(references_[r]), observed_references_[r]);
    for (std::size_t t = 0; t < observed_plane_.size(); ++t) {
      const double* q = p + 6 + 3 * t;
      add(placed_tag_corners({-1, q[0], q[1], q[2] * 180.0 / std::numbers::pi, plane_sizes_[t]}), observed_plane_[t]);
    }
  }

  // The residuals at `param` and, when asked for, their Jacobian by forward differences.
  bool compute(cv::InputArray param, cv::OutputArray err, cv::OutputArray jacobian) const {
    cv::Mat p = param.getMat();
    const int n = p.rows * p.cols, m = residual_count();
    err.create(m, 1, CV_64F);
    cv::Mat e = err.getMat();
    residuals(p.ptr<double>(), e.ptr<double>());
    if (jacobian.needed()) {
      jacobian.create(m, n, CV_64F);
      cv::Mat j = jacobian.getMat();
      cv::Mat shifted = p.clone();
      std::vector<double> moved(static_cast<std::size_t>(m));
      for (int c = 0; c < n; ++c) {
        const double step = 1e-7 * std::max(1.0, std::abs(p.at<double>(c)));
        shifted.at<double>(c) = p.at<double>(c) + step;
        residuals(shifted.ptr<double>(), moved.data());
        shifted.at<double>(c) = p.at<double>(c);
        for (int r = 0; r < m; ++r) j.at<double>(r, c) = (moved[static_cast<std::size_t>(r)] - e.at<double>(r)) / step;
      }
    }
    return true;
  }

  static cv::Matx33d rotation_of(const double* p) {
    cv::Matx33d rotation;
    cv::Rodrigues(cv::Vec3d(p[0], p[1], p[2]), rotation);
    return rotation;
  }

 private:
  const CameraDescription& camera_;
  std::vector<std::array<cv::Point2d, 4>> observed_references_;
  std::vector<PlacedTag> references_;
  std::vector<std::array<cv::Point2d, 4>> observed_plane_;
  std::vector<double> plane_sizes_;
};

// Levenberg–Marquardt on the normal equations with Marquardt's diagonal scaling: a few dozen parameters at most.
void levenberg_marquardt(const JointFit& fit, cv::Mat& p) {
  cv::Mat r, j;
  fit.compute(p, r, j);
  double cost = r.dot(r), lambda = 1e-3;
  for (int iteration = 0; iteration < 100; ++iteration) {
    const cv::Mat normal = j.t() * j, gradient = j.t() * r;
    bool improved = false;
    for (int attempt = 0; attempt < 12 && !improved; ++attempt) {
      cv::Mat damped = normal.clone();
      for (int d = 0; d < damped.rows; ++d) damped.at<double>(d, d) *= 1 + lambda;
      cv::Mat step;
      if (!cv::solve(damped, -gradient, step, cv::DECOMP_CHOLESKY)) cv::solve(damped, -gradient, step, cv::DECOMP_SVD);
      const cv::Mat trial = p + step;
      cv::Mat trial_r;
      fit.compute(trial, trial_r, cv::noArray());
      const double trial_cost = trial_r.dot(trial_r);
      if (trial_cost < cost) {
        improved = true;
        const double decrease = cost - trial_cost;
        p = trial;
        cost = trial_cost;
        lambda = std::max(lambda / 3, 1e-9);
        if (decrease < 1e-12 * (1 + cost)) return;
        fit.compute(p, r, j);
      } else {
        lambda *= 4;
      }
    }
    if (!improved) return;  // at the minimum to machine precision
  }
}

double rms(const double* residual, int count) {
  double sum = 0;
  for (int i = 0; i < count; ++i) sum += residual[i] * residual[i];
  return count > 0 ? std::sqrt(sum / (count / 2)) : 0;
}

struct FitResult {
  CameraPose pose;
  std::vector<double> reference_rms, plane_rms;
  double rms_px = 0;
};

FitResult fit_jointly(const CameraDescription& camera, const CameraPose& start,
                      const std::vector<const Evidence*>& refs, const std::vector<const Evidence*>& plane) {
  std::vector<std::array<cv::Point2d, 4>> observed_refs, observed_plane;
  std::vector<PlacedTag> placed;
  std::vector<double> sizes;
  for (const Evidence* e : refs) {
    observed_refs.push_back(undistorted_corners(*e->detection, camera));
    placed.push_back(*e->placed);
  }
  cv::Mat p(6 + 3 * static_cast<int>(plane.size()), 1, CV_64F);
  cv::Vec3d rvec;
  cv::Rodrigues(start.rotation, rvec);
  for (int i = 0; i < 3; ++i) p.at<double>(i) = rvec[i], p.at<double>(3 + i) = start.translation[i];
  int row = 6;
  for (const Evidence* e : plane) {
    observed_plane.push_back(undistorted_corners(*e->detection, camera));
    sizes.push_back(e->size_m);
    const TablePlaneTag seen = locate_on_table(*e->detection, camera, start, e->size_m);
    p.at<double>(row++) = seen.pose.x;
    p.at<double>(row++) = seen.pose.y;
    p.at<double>(row++) = seen.pose.theta_deg * std::numbers::pi / 180.0;
  }
  const auto fit = std::make_unique<JointFit>(camera, observed_refs, placed, observed_plane, sizes);
  levenberg_marquardt(*fit, p);

  FitResult result;
  std::vector<double> residual(static_cast<std::size_t>(fit->residual_count()));
  fit->residuals(p.ptr<double>(), residual.data());
  for (std::size_t r = 0; r < refs.size(); ++r) result.reference_rms.push_back(rms(residual.data() + 8 * r, 8));
  for (std::size_t t = 0; t < plane.size(); ++t)
    result.plane_rms.push_back(rms(residual.data() + 8 * (refs.size() + t), 8));
  result.rms_px = rms(residual.data(), fit->residual_count());
  result.pose.rotation = JointFit::rotation_of(p.ptr<double>());
  result.pose.translation = {p.at<double>(3), p.at<double>(4), p.at<double>(5)};
  return result;
}

double perimeter_px(const TagDetection& d) {
  double sum = 0;
  for (int i = 0; i < 4; ++i)
    sum += cv::norm(d.corners[static_cast<std::size_t>(i)] - d.corners[static_cast<std::size_t>((i + 1) % 4)]);
  return sum;
}

}  // namespace

std::vector<PlacedTag> reference_layout(const CameraDescription& camera, int object_reference_id,
                                        double object_tag_size_m) {
  std::vector<PlacedTag> layout = camera.reference_tags;
  if (layout.empty() && object_reference_id >= 0) layout.push_back({object_reference_id, 0, 0, 0, 0});
  for (PlacedTag& tag : layout)
    if (!(tag.size_m > 0))
      tag.size_m = camera.reference_tag_size_m > 0 ? camera.reference_tag_size_m : object_tag_size_m;
  return layout;
}

TableFrame estimate_table_frame(const std::vector<TagDetection>& detections, const std::vector<PlacedTag>& references,
                                const std::map<int, double>& plane_tags, const CameraDescription& camera,
                                const TableFrameOptions& options) {
  std::vector<Issue> issues;
  auto error = [&](IssueKind kind, int id, std::string message) {
    issues.push_back(Issue{kind, Severity::error, id, 0, std::move(message)});
  };
  std::map<int, int> seen;
  for (const TagDetection& d : detections) ++seen[d.id];

  std::vector<Evidence> evidence;
  std::vector<int> reference_ids;
  for (const PlacedTag& placed : references) {
    reference_ids.push_back(placed.id);
    if (seen[placed.id] > 1)
      error(IssueKind::duplicate_tag, placed.id,
            "reference tag " + std::to_string(placed.id) + " was seen " + std::to_string(seen[placed.id]) + " times");
  }
  for (const TagDetection& d : detections) {
    if (seen[d.id] != 1) continue;
    Evidence e;
    e.detection = &d;
    e.id = d.id;
    const auto placed =
        std::find_if(references.begin(), references.end(), [&](const PlacedTag& p) { return p.id == d.id; });
    if (placed != references.end()) {
      e.placed = &*placed;
      e.size_m = placed->size_m;
    } else if (const auto plane = plane_tags.find(d.id); plane != plane_tags.end()) {
      e.size_m = plane->second;
    } else {
      continue;
    }
    std::vector<TagPose3> solutions = tag_pose_solutions(d, camera, e.size_m);
    if (solutions.empty()) continue;
    if (solutions.size() > 1 &&
        solutions[1].reprojection_px >
            options.alternative_ratio * solutions[0].reprojection_px + options.alternative_slack_px)
      solutions.resize(1);
    e.solutions = std::move(solutions);
    evidence.push_back(std::move(e));
  }
  if (!issues.empty()) throw PerceptionError(issues);
  if (std::none_of(evidence.begin(), evidence.end(), [](const Evidence& e) { return e.reference(); })) {
    const std::string which = references.size() == 1 ? "reference tag " + id_list(reference_ids)
                                                     : "none of the reference tags " + id_list(reference_ids);
    error(IssueKind::reference_tag_missing, references.empty() ? -1 : references.front().id,
          which + (references.size() == 1 ? " (the table frame, hidden link l0) was not found" : " was found"));
    throw PerceptionError(issues);
  }

  // Every solution of every tag is a hypothesis for the table normal; the one most tags agree with wins.
  std::vector<Hypothesis> hypotheses;
  for (const Evidence& e : evidence)
    for (const TagPose3& s : e.solutions)
      hypotheses.push_back(refined(table_normal_in_camera(s), evidence, options.coplanar_deg));
  const Hypothesis best = *std::min_element(hypotheses.begin(), hypotheses.end(), better);
  const Hypothesis* rival = nullptr;
  for (const Hypothesis& h : hypotheses)
    if (angle_deg(h.normal, best.normal) > 2 * options.coplanar_deg && (rival == nullptr || better(h, *rival)))
      rival = &h;

  TableFrame frame;
  frame.alternative_deg = rival ? angle_deg(rival->normal, best.normal) : 0;
  std::vector<int> inlier_ids, outlier_ids;
  for (std::size_t i = 0; i < evidence.size(); ++i)
    (std::find(best.inliers.begin(), best.inliers.end(), i) != best.inliers.end() ? inlier_ids : outlier_ids)
        .push_back(evidence[i].id);
  if (rival != nullptr && rival->inliers.size() == best.inliers.size()) {
    error(IssueKind::table_frame_ambiguous, -1,
          "the table plane is ambiguous: tag(s) " + id_list(inlier_ids) + " fit two planes " +
              detail::fixed(frame.alternative_deg, 0) + " deg apart equally well (" +
              std::to_string(best.inliers.size()) +
              " tag(s) each); a small tag's pose has two solutions: put more tags in view (the object's, or four "
              "corner tags) or use a larger reference tag");
    throw PerceptionError(issues);
  }
  if (2 * best.inliers.size() < evidence.size()) {
    error(IssueKind::table_frame_inconsistent, -1,
          "the tags disagree about the table plane: only " + std::to_string(best.inliers.size()) + " of " +
              std::to_string(evidence.size()) + " (tags " + id_list(inlier_ids) + ") lie on a common plane");
    throw PerceptionError(issues);
  }
  std::vector<const Evidence*> refs, plane;
  for (std::size_t i : best.inliers) (evidence[i].reference() ? refs : plane).push_back(&evidence[i]);
  for (std::size_t i = 0; i < evidence.size(); ++i)
    if (evidence[i].reference() && std::find(best.inliers.begin(), best.inliers.end(), i) == best.inliers.end())
      error(IssueKind::table_frame_inconsistent, evidence[i].id,
            "reference tag " + std::to_string(evidence[i].id) + " is not coplanar with the other tags on the table " +
                "(tags " + id_list(inlier_ids) + "): tilted or lifted");
  if (!issues.empty()) throw PerceptionError(issues);

  // Start from the reference tag seen largest, in its solution on the common plane; fit everything jointly.
  const Evidence* anchor = *std::max_element(refs.begin(), refs.end(), [](const Evidence* a, const Evidence* b) {
    return perimeter_px(*a->detection) < perimeter_px(*b->detection);
  });
  const std::size_t anchor_index = static_cast<std::size_t>(anchor - evidence.data());
  // The anchor's own normal is that of one small tag; turn it onto the consensus of all agreeing tags.
  TagPose3 anchor_pose = anchor->solutions[best.choice[anchor_index]];
  {
    const cv::Vec3d from = table_normal_in_camera(anchor_pose), to = best.normal;
    const cv::Vec3d axis = from.cross(to);
    const double sine = cv::norm(axis), cosine = from.dot(to) / (cv::norm(from) * cv::norm(to));
    if (sine > 1e-12) {
      cv::Matx33d turn;
      cv::Rodrigues(axis * (std::atan2(sine, cosine) / sine), turn);
      anchor_pose.rotation = turn * anchor_pose.rotation;
    }
  }
  const CameraPose start = camera_pose_from_placed_tag(anchor_pose, *anchor->placed);
  FitResult fit;
  for (int round = 0; round < 2; ++round) {
    fit = fit_jointly(camera, start, refs, plane);
    std::vector<const Evidence*> kept;
    for (std::size_t t = 0; t < plane.size(); ++t)
      if (fit.plane_rms[t] <= options.max_fit_px)
        kept.push_back(plane[t]);
      else
        outlier_ids.push_back(plane[t]->id);
    if (kept.size() == plane.size()) break;
    plane = kept;
  }
  for (std::size_t r = 0; r < refs.size(); ++r)
    if (fit.reference_rms[r] > options.max_fit_px)
      error(IssueKind::table_frame_inconsistent, refs[r]->id,
            "reference tag " + std::to_string(refs[r]->id) + " is " + detail::fixed(fit.reference_rms[r], 1) +
                " px (RMS) from where the other tags put it (limit " + detail::fixed(options.max_fit_px, 1) +
                " px): moved from its place, or its size is wrong");
  if (!issues.empty()) throw PerceptionError(issues);

  frame.pose = fit.pose;
  frame.rms_px = fit.rms_px;
  for (const Evidence* e : refs) frame.reference_ids.push_back(e->id);
  for (const Evidence* e : plane) frame.plane_ids.push_back(e->id);
  frame.rejected_ids = outlier_ids;
  std::sort(frame.reference_ids.begin(), frame.reference_ids.end());
  std::sort(frame.plane_ids.begin(), frame.plane_ids.end());
  std::sort(frame.rejected_ids.begin(), frame.rejected_ids.end());
  return frame;
}

FusedTableFrame estimate_table_frame(const std::vector<std::vector<TagDetection>>& frames,
                                     const std::vector<PlacedTag>& references, const std::map<int, double>& plane_tags,
                                     const CameraDescription& camera, const TableFrameOptions& options,
                                     double max_spread_deg, double max_spread_m) {
  if (frames.empty()) throw std::invalid_argument("no image to estimate the table frame from");
  FusedTableFrame fused;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    try {
      fused.frames.push_back(estimate_table_frame(frames[f], references, plane_tags, camera, options));
    } catch (const PerceptionError& e) {
      if (frames.size() == 1) throw;
      std::vector<Issue> named = e.issues();
      for (Issue& issue : named) issue.message = "image " + std::to_string(f + 1) + ": " + issue.message;
      throw PerceptionError(named);
    }
  }
  const FusedTableFrame mean = fuse_table_frames(fused.frames, max_spread_deg, max_spread_m);
  fused.pose = mean.pose;
  fused.spread_deg = mean.spread_deg;
  fused.spread_m = mean.spread_m;
  return fused;
}

FusedTableFrame fuse_table_frames(const std::vector<TableFrame>& frames, double max_spread_deg, double max_spread_m) {
  if (frames.empty()) throw std::invalid_argument("no table frame to fuse");
  FusedTableFrame fused;
  fused.frames = frames;
  // Mean rotation (the nearest rotation to the sum) and mean camera centre.
  cv::Matx33d sum = cv::Matx33d::zeros();
  cv::Vec3d centre(0, 0, 0);
  for (const TableFrame& f : fused.frames) {
    sum += f.pose.rotation;
    centre += f.pose.centre_in_table();
  }
  centre *= 1.0 / static_cast<double>(fused.frames.size());
  cv::Mat w, u, vt;
  cv::SVD::compute(cv::Mat(sum), w, u, vt);
  cv::Mat rotation = u * vt;
  if (cv::determinant(rotation) < 0) rotation = -rotation;
  fused.pose.rotation = cv::Matx33d(rotation);
  fused.pose.translation = -(fused.pose.rotation * centre);
  std::vector<Issue> issues;
  for (std::size_t f = 0; f < fused.frames.size(); ++f) {
    const cv::Matx33d relative = fused.frames[f].pose.rotation * fused.pose.rotation.t();
    const double angle = std::acos(std::clamp((relative(0, 0) + relative(1, 1) + relative(2, 2) - 1) / 2, -1.0, 1.0)) *
                         180.0 / std::numbers::pi;
    const double offset = cv::norm(fused.frames[f].pose.centre_in_table() - centre);
    fused.spread_deg = std::max(fused.spread_deg, angle);
    fused.spread_m = std::max(fused.spread_m, offset);
    if (angle > max_spread_deg || offset > max_spread_m)
      issues.push_back(Issue{IssueKind::table_frame_inconsistent, Severity::error, -1, 0,
                             "image " + std::to_string(f + 1) + " puts the camera " + detail::fixed(angle, 2) +
                                 " deg and " + detail::fixed(offset * 1000, 1) +
                                 " mm from the mean of all images (limits " + detail::fixed(max_spread_deg, 2) +
                                 " deg, " + detail::fixed(max_spread_m * 1000, 1) +
                                 " mm): the camera or the reference tags moved"});
  }
  if (!issues.empty()) throw PerceptionError(issues);
  return fused;
}

}  // namespace artiplan::perception
