// From tag detections to link readings, with every check of the reading.
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "artiplan/perception/perceive.hpp"
#include "artiplan/perception/tag_pose.hpp"

namespace artiplan::perception {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string fixed(double value, int decimals) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(decimals);
  out << value;
  return out.str();
}

std::string link_name(std::size_t link) { return "link l" + std::to_string(link); }

class IssueList {
 public:
  void add(IssueKind kind, Severity severity, int tag_id, std::size_t link, std::string message) {
    issues_.push_back(Issue{kind, severity, tag_id, link, std::move(message)});
  }
  void error(IssueKind kind, int tag_id, std::size_t link, std::string message) {
    add(kind, Severity::error, tag_id, link, std::move(message));
  }
  void warning(IssueKind kind, int tag_id, std::size_t link, std::string message) {
    add(kind, Severity::warning, tag_id, link, std::move(message));
  }
  [[nodiscard]] bool has_errors() const {
    return std::any_of(issues_.begin(), issues_.end(), [](const Issue& i) { return i.severity == Severity::error; });
  }
  void throw_if_errors() const {
    if (has_errors()) throw PerceptionError(issues_);
  }
  [[nodiscard]] std::vector<Issue> take() { return std::move(issues_); }

 private:
  std::vector<Issue> issues_;
};

CameraPose find_camera_pose(const std::vector<TagDetection>& detections, const articulated::ObjectDescription& object,
                            const CameraDescription& camera, IssueList& issues) {
  if (!camera.pose_from_reference_tag) {
    if (!camera.pose)
      throw std::invalid_argument("the camera description has no pose and does not ask for the reference tag");
    return *camera.pose;
  }
  const int reference = object.reference_tag_id;
  if (reference < 0)
    throw std::invalid_argument("the camera pose is to come from the reference tag, but the object '" + object.name +
                                "' names no reference tag");
  std::vector<const TagDetection*> seen;
  for (const TagDetection& d : detections)
    if (d.id == reference) seen.push_back(&d);
  if (seen.empty()) {
    issues.error(IssueKind::reference_tag_missing, reference, 0,
                 "reference tag " + std::to_string(reference) + " (the table frame, hidden link l0) was not found");
    issues.throw_if_errors();
  }
  if (seen.size() > 1) {
    issues.error(IssueKind::duplicate_tag, reference, 0,
                 "reference tag " + std::to_string(reference) + " was seen " + std::to_string(seen.size()) + " times");
    issues.throw_if_errors();
  }
  const double size = camera.reference_tag_size_m > 0 ? camera.reference_tag_size_m : object.tag_size_m;
  return camera_pose_from_reference_tag(estimate_tag_pose3(*seen.front(), camera, size));
}

articulated::Point2 along(const articulated::Point2& from, double heading_deg, double distance) {
  const double r = heading_deg * kPi / 180;
  return {from.x + distance * std::cos(r), from.y + distance * std::sin(r)};
}

double distance(const articulated::Point2& a, const articulated::Point2& b) { return std::hypot(a.x - b.x, a.y - b.y); }

std::string pixel(const cv::Point2d& p) {
  std::string text = "(";  // built by appending: g++ 12 warns falsely (-Wrestrict) on "literal" + temporary
  text += fixed(p.x, 0);
  text += ", ";
  text += fixed(p.y, 0);
  text += ") px";
  return text;
}

void check_ambiguity(const std::vector<double>& angles, const Discretised& discrete, const PerceptionOptions& options,
                     const std::vector<LinkReading>& links, IssueList& issues) {
  const double tolerance = options.tolerance_deg();
  const int delta = options.granularity_deg;
  const bool joints = options.model == articulated::Model::basic;
  for (std::size_t i = 0; i < angles.size(); ++i) {
    const double deviation = discrete.deviation_deg[i];
    if (std::abs(deviation) <= tolerance) continue;
    const double nearest = articulated::normalize_degrees(discrete.steps[i] * delta);
    const double other = articulated::normalize_degrees(nearest + (deviation > 0 ? delta : -delta));
    const std::string what = joints ? "joint j" + std::to_string(i + 1) + " angle" : link_name(i + 1) + " orientation";
    issues.error(IssueKind::ambiguous_angle, links[i].tag_id, i + 1,
                 what + " " + fixed(angles[i], 1) + " deg is " + fixed(std::abs(deviation), 1) + " deg from " +
                     fixed(nearest, 0) + " and " + fixed(delta - std::abs(deviation), 1) + " deg from " +
                     fixed(other, 0) + " (granularity " + std::to_string(delta) + ", tolerance " +
                     fixed(tolerance, 1) + "): ambiguous, not rounded");
  }
}

}  // namespace

std::vector<double> Perception::absolute_deg() const {
  std::vector<double> result;
  for (const LinkReading& link : links) result.push_back(link.absolute_deg);
  return result;
}

std::vector<double> Perception::relative_deg() const {
  std::vector<double> result;
  for (const LinkReading& link : links) result.push_back(link.relative_deg);
  return result;
}

Perception read_configuration(const std::vector<TagDetection>& detections, const articulated::ObjectDescription& object,
                              const CameraDescription& camera, const PerceptionOptions& options) {
  const std::size_t n = object.object.num_links();
  if (n == 0) throw std::invalid_argument("the object '" + object.name + "' has no links");
  if (object.tags.size() != n)
    throw std::invalid_argument("the object '" + object.name + "' has " + std::to_string(n) + " links but " +
                                std::to_string(object.tags.size()) + " tags");
  if (!(object.tag_size_m > 0)) throw std::invalid_argument("the object's tag size must be positive");
  (void)discretise({}, options.granularity_deg);  // validates the granularity before any work

  IssueList issues;
  Perception result;
  result.granularity_deg = options.granularity_deg;
  result.model = options.model;
  result.detections = detections;
  result.camera_pose = find_camera_pose(detections, object, camera, issues);

  std::map<int, std::size_t> link_of_tag;
  for (std::size_t i = 0; i < n; ++i) link_of_tag[object.tags[i].tag_id] = i;
  std::map<int, std::vector<const TagDetection*>> seen;
  for (const TagDetection& d : detections) {
    if (d.id == object.reference_tag_id) continue;
    if (link_of_tag.count(d.id) == 0) {
      issues.add(IssueKind::unknown_tag, options.unknown_tag_is_error ? Severity::error : Severity::warning, d.id, 0,
                 "tag " + std::to_string(d.id) + " at " + pixel(d.centre) + " belongs to no link of '" + object.name +
                     "'");
      continue;
    }
    seen[d.id].push_back(&d);
  }

  std::vector<bool> readable(n, false);
  result.links.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    LinkReading& reading = result.links[i];
    reading.link = i + 1;
    reading.tag_id = object.tags[i].tag_id;
    const auto found = seen.find(reading.tag_id);
    if (found == seen.end()) {
      issues.error(IssueKind::tag_missing, reading.tag_id, i + 1,
                   "tag " + std::to_string(reading.tag_id) + " of " + link_name(i + 1) + " was not found");
      continue;
    }
    if (found->second.size() > 1) {
      std::string where;
      for (const TagDetection* d : found->second) where += (where.empty() ? "" : ", ") + pixel(d->centre);
      issues.error(IssueKind::duplicate_tag, reading.tag_id, i + 1,
                   "tag " + std::to_string(reading.tag_id) + " of " + link_name(i + 1) + " was seen " +
                       std::to_string(found->second.size()) + " times, at " + where);
      continue;
    }
    const TagDetection& detection = *found->second.front();
    TablePlaneTag tag;
    try {
      tag = locate_on_table(detection, camera, result.camera_pose, object.tag_size_m);
    } catch (const std::invalid_argument& e) {
      issues.error(IssueKind::out_of_plane, reading.tag_id, i + 1, link_name(i + 1) + ": " + e.what());
      continue;
    }
    readable[i] = true;
    reading.decision_margin = detection.decision_margin;
    reading.reprojection_px = tag.reprojection_px;
    reading.tilt_deg = tag.tilt_deg;
    reading.height_m = tag.height_m;
    reading.tag_position = {tag.pose.x, tag.pose.y};
    reading.absolute_deg = articulated::normalize_degrees(tag.pose.theta_deg - object.object.base.theta_deg);
    reading.joint_upstream = along(reading.tag_position, tag.pose.theta_deg + 180, object.tags[i].offset_m);
    reading.joint_downstream = along(reading.joint_upstream, tag.pose.theta_deg, object.object.link_lengths[i]);

    const std::string tag_name = "tag " + std::to_string(reading.tag_id) + " of " + link_name(i + 1);
    if (tag.tilt_deg > options.max_tilt_deg || std::abs(tag.height_m) > options.max_height_m)
      issues.error(IssueKind::out_of_plane, reading.tag_id, i + 1,
                   tag_name + " is out of the table plane: tilted " + fixed(tag.tilt_deg, 1) + " deg (limit " +
                       fixed(options.max_tilt_deg, 1) + "), " + fixed(tag.height_m * 1000, 0) + " mm from it (limit " +
                       fixed(options.max_height_m * 1000, 0) + ")");
    if (tag.reprojection_px > options.max_reprojection_px)
      issues.warning(IssueKind::poor_detection, reading.tag_id, i + 1,
                     tag_name + ": reprojection error " + fixed(tag.reprojection_px, 2) + " px (limit " +
                         fixed(options.max_reprojection_px, 2) + ")");
    if (detection.decision_margin < options.min_decision_margin)
      issues.warning(IssueKind::poor_detection, reading.tag_id, i + 1,
                     tag_name + ": decision margin " + fixed(detection.decision_margin, 1) + " (limit " +
                         fixed(options.min_decision_margin, 1) + ")");
  }

  // The chain: each link's upstream joint where the previous link ends.
  const articulated::Point2 base{object.object.base.x, object.object.base.y};
  for (std::size_t i = 0; i < n; ++i) {
    if (!readable[i]) continue;
    LinkReading& reading = result.links[i];
    if (i == 0) {
      reading.joint_gap_m = distance(reading.joint_upstream, base);
      if (options.max_base_offset_m >= 0 && reading.joint_gap_m > options.max_base_offset_m)
        issues.error(IssueKind::broken_chain, reading.tag_id, 1,
                     "joint j1 of link l1 is " + fixed(reading.joint_gap_m * 1000, 0) +
                         " mm from the object's base (limit " + fixed(options.max_base_offset_m * 1000, 0) + " mm)");
      continue;
    }
    if (!readable[i - 1]) continue;
    reading.joint_gap_m = distance(reading.joint_upstream, result.links[i - 1].joint_downstream);
    if (reading.joint_gap_m > options.max_joint_gap_m)
      issues.error(IssueKind::broken_chain, reading.tag_id, i + 1,
                   "joint j" + std::to_string(i + 1) + " between link l" + std::to_string(i) + " and link l" +
                       std::to_string(i + 1) + " is broken: the links' ends are " +
                       fixed(reading.joint_gap_m * 1000, 0) + " mm apart (limit " +
                       fixed(options.max_joint_gap_m * 1000, 0) + " mm)");
  }
  issues.throw_if_errors();  // the angles below need every link

  const std::vector<double> absolute = result.absolute_deg();
  const std::vector<double> relative = articulated::to_relative(absolute);
  for (std::size_t i = 0; i < n; ++i) result.links[i].relative_deg = relative[i];
  result.absolute = discretise(absolute, options.granularity_deg);
  result.relative = discretise(relative, options.granularity_deg);
  if (options.model == articulated::Model::conditional) {
    check_ambiguity(absolute, result.absolute, options, result.links, issues);
    result.configuration_steps = result.absolute.steps;
  } else {
    check_ambiguity(relative, result.relative, options, result.links, issues);
    result.configuration_steps = absolute_steps_from_relative(result.relative.steps, options.granularity_deg);
  }
  issues.throw_if_errors();
  result.issues = issues.take();
  return result;
}

}  // namespace artiplan::perception
