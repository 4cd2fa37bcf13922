// From tag detections to link readings, with every check of the reading.
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include "artiplan/perception/perceive.hpp"
#include "artiplan/perception/table_frame.hpp"
#include "artiplan/perception/tag_pose.hpp"
#include "perception/text_format.hpp"

namespace artiplan::perception {
namespace {

std::string link_name(std::size_t link) {
  return "link l" + std::to_string(link);
}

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
  [[nodiscard]] std::size_t size() const { return issues_.size(); }

 private:
  std::vector<Issue> issues_;
};

CameraPose find_camera_pose(const std::vector<TagDetection>& detections, const articulated::ObjectDescription& object,
                            const CameraDescription& camera, std::optional<TableFrame>& frame) {
  if (!camera.pose_from_reference_tag) {
    if (!camera.pose)
      throw std::invalid_argument("the camera description has no pose and does not ask for the reference tag");
    return *camera.pose;
  }
  const std::vector<PlacedTag> layout = reference_layout(camera, object.reference_tag_id, object.tag_size_m);
  if (layout.empty())
    throw std::invalid_argument("the camera pose is to come from the reference tag, but the object '" + object.name +
                                "' names no reference tag and the camera lists no reference_tags");
  std::map<int, double> on_table;
  for (const articulated::LinkTag& tag : object.tags) on_table[tag.tag_id] = object.tag_size_m;
  frame = estimate_table_frame(detections, layout, on_table, camera);
  return frame->pose;
}

articulated::Point2 along(const articulated::Point2& from, double heading_deg, double distance) {
  const double r = heading_deg * std::numbers::pi / 180;
  return {from.x + distance * std::cos(r), from.y + distance * std::sin(r)};
}

double distance(const articulated::Point2& a, const articulated::Point2& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

std::string pixel(const cv::Point2d& p) {
  std::string text = "(";  // built by appending: g++ 12 warns falsely (-Wrestrict) on "literal" + temporary
  text += detail::fixed(p.x, 0);
  text += ", ";
  text += detail::fixed(p.y, 0);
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
                 what + " " + detail::fixed(angles[i], 1) + " deg is " + detail::fixed(std::abs(deviation), 1) +
                     " deg from " + detail::fixed(nearest, 0) + " and " +
                     detail::fixed(delta - std::abs(deviation), 1) + " deg from " + detail::fixed(other, 0) +
                     " (granularity " + std::to_string(delta) + ", tolerance " + detail::fixed(tolerance, 1) +
                     "): ambiguous, not rounded");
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

namespace {

void check_inputs(const articulated::ObjectDescription& object, const PerceptionOptions& options) {
  const std::size_t n = object.object.num_links();
  if (n == 0) throw std::invalid_argument("the object '" + object.name + "' has no links");
  if (object.tags.size() != n)
    throw std::invalid_argument("the object '" + object.name + "' has " + std::to_string(n) + " links but " +
                                std::to_string(object.tags.size()) + " tags");
  if (!(object.tag_size_m > 0)) throw std::invalid_argument("the object's tag size must be positive");
  (void)discretise({}, options.granularity_deg);  // validates the granularity before any work
  for (std::size_t link : options.held_links)
    if (link < 1 || link > n)
      throw std::invalid_argument("held link l" + std::to_string(link) + " is not a link of '" + object.name + "'");
}

// One frame's readings: per link the reading if its tag was seen once and located on the table.
struct FrameReadings {
  std::vector<std::optional<LinkReading>> links;
  std::vector<bool> refused;  // the tag was seen but its reading is an error (duplicate, off the table)
};

FrameReadings measure_frame(const std::vector<TagDetection>& detections, const articulated::ObjectDescription& object,
                            const CameraDescription& camera, const CameraPose& pose, const PerceptionOptions& options,
                            const std::string& prefix, IssueList& issues) {
  const std::size_t n = object.object.num_links();
  std::set<int> reference_ids;
  for (const PlacedTag& tag : reference_layout(camera, object.reference_tag_id, object.tag_size_m))
    reference_ids.insert(tag.id);
  std::map<int, std::size_t> link_of_tag;
  for (std::size_t i = 0; i < n; ++i) link_of_tag[object.tags[i].tag_id] = i;
  std::map<int, std::vector<const TagDetection*>> seen;
  for (const TagDetection& d : detections) {
    if (reference_ids.count(d.id) > 0) continue;
    if (link_of_tag.count(d.id) == 0) {
      issues.add(IssueKind::unknown_tag, options.unknown_tag_is_error ? Severity::error : Severity::warning, d.id, 0,
                 prefix + "tag " + std::to_string(d.id) + " at " + pixel(d.centre) + " belongs to no link of '" +
                     object.name + "'");
      continue;
    }
    seen[d.id].push_back(&d);
  }

  FrameReadings frame;
  frame.links.resize(n);
  frame.refused.assign(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    const int tag_id = object.tags[i].tag_id;
    const auto found = seen.find(tag_id);
    if (found == seen.end()) continue;
    const std::string tag_name = "tag " + std::to_string(tag_id) + " of " + link_name(i + 1);
    if (found->second.size() > 1) {
      std::string where;
      for (const TagDetection* d : found->second) where += (where.empty() ? "" : ", ") + pixel(d->centre);
      issues.error(IssueKind::duplicate_tag, tag_id, i + 1,
                   prefix + tag_name + " was seen " + std::to_string(found->second.size()) + " times, at " + where);
      frame.refused[i] = true;
      continue;
    }
    const TagDetection& detection = *found->second.front();
    TablePlaneTag tag;
    try {
      tag = locate_on_table(detection, camera, pose, object.tag_size_m);
    } catch (const std::invalid_argument& e) {
      issues.error(IssueKind::out_of_plane, tag_id, i + 1, prefix + link_name(i + 1) + ": " + e.what());
      frame.refused[i] = true;
      continue;
    }
    LinkReading reading;
    reading.link = i + 1;
    reading.tag_id = tag_id;
    reading.decision_margin = detection.decision_margin;
    reading.reprojection_px = tag.reprojection_px;
    reading.tilt_deg = tag.tilt_deg;
    reading.height_m = tag.height_m;
    reading.tag_position = {tag.pose.x, tag.pose.y};
    reading.absolute_deg = articulated::normalize_degrees(tag.pose.theta_deg - object.object.base.theta_deg);
    if (tag.tilt_deg > options.max_tilt_deg || std::abs(tag.height_m) > options.max_height_m) {
      issues.error(IssueKind::out_of_plane, tag_id, i + 1,
                   prefix + tag_name + " is out of the table plane: tilted " + detail::fixed(tag.tilt_deg, 1) +
                       " deg (limit " + detail::fixed(options.max_tilt_deg, 1) + "), " +
                       detail::fixed(tag.height_m * 1000, 0) + " mm from it (limit " +
                       detail::fixed(options.max_height_m * 1000, 0) + ")");
      frame.refused[i] = true;
    }
    if (tag.reprojection_px > options.max_reprojection_px)
      issues.warning(IssueKind::poor_detection, tag_id, i + 1,
                     prefix + tag_name + ": reprojection error " + detail::fixed(tag.reprojection_px, 2) +
                         " px (limit " + detail::fixed(options.max_reprojection_px, 2) + ")");
    if (detection.decision_margin < options.min_decision_margin)
      issues.warning(IssueKind::poor_detection, tag_id, i + 1,
                     prefix + tag_name + ": decision margin " + detail::fixed(detection.decision_margin, 1) +
                         " (limit " + detail::fixed(options.min_decision_margin, 1) + ")");
    frame.links[i] = reading;
  }
  return frame;
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t m = values.size() / 2;
  return values.size() % 2 == 1 ? values[m] : (values[m - 1] + values[m]) / 2;
}

// The median of one link's readings over the frames that saw it; its spread decides whether they agree.
LinkReading fuse_link(const std::vector<LinkReading>& readings, const PerceptionOptions& options, IssueList& issues) {
  LinkReading fused = readings.front();
  fused.frames_seen = readings.size();
  if (readings.size() == 1) return fused;
  const double reference = readings.front().absolute_deg;
  std::vector<double> turns, xs, ys, heights;
  for (const LinkReading& r : readings) {
    turns.push_back(std::remainder(r.absolute_deg - reference, 360.0));
    xs.push_back(r.tag_position.x);
    ys.push_back(r.tag_position.y);
    heights.push_back(r.height_m);
    fused.decision_margin = std::min(fused.decision_margin, r.decision_margin);
    fused.reprojection_px = std::max(fused.reprojection_px, r.reprojection_px);
    fused.tilt_deg = std::max(fused.tilt_deg, r.tilt_deg);
  }
  fused.absolute_deg = articulated::normalize_degrees(reference + median(turns));
  fused.tag_position = {median(xs), median(ys)};
  fused.height_m = median(heights);
  double spread_m = 0;
  for (const LinkReading& r : readings) {
    fused.spread_deg = std::max(fused.spread_deg, std::abs(std::remainder(r.absolute_deg - fused.absolute_deg, 360.0)));
    spread_m = std::max(spread_m, distance(r.tag_position, fused.tag_position));
  }
  if (fused.spread_deg > options.max_frame_spread_deg || spread_m > options.max_frame_spread_m) {
    std::string values;
    for (const LinkReading& r : readings) values += (values.empty() ? "" : ", ") + detail::fixed(r.absolute_deg, 1);
    issues.error(IssueKind::unstable_link, fused.tag_id, fused.link,
                 link_name(fused.link) + " is unstable over " + std::to_string(readings.size()) +
                     " frames: orientations " + values + " deg (spread " + detail::fixed(fused.spread_deg, 1) +
                     " deg, limit " + detail::fixed(options.max_frame_spread_deg, 1) + "), tag moved " +
                     detail::fixed(spread_m * 1000, 0) + " mm (limit " +
                     detail::fixed(options.max_frame_spread_m * 1000, 0) + "): not fused");
  }
  return fused;
}

// The camera pose of every frame: given, or the mean of the table frames of the frames that show the reference tags
// (the camera and the table are still; a frame where a gripper hides the reference tags is still usable).
CameraPose camera_pose_for_frames(const std::vector<std::vector<TagDetection>>& frames,
                                  const articulated::ObjectDescription& object, const CameraDescription& camera,
                                  std::optional<TableFrame>& table_frame) {
  std::vector<TableFrame> found;
  std::optional<PerceptionError> first_failure;
  std::vector<std::size_t> used;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    try {
      std::optional<TableFrame> frame;
      const CameraPose pose = find_camera_pose(frames[f], object, camera, frame);
      if (!frame) return pose;  // given in the camera description
      found.push_back(*frame);
      used.push_back(f);
    } catch (const PerceptionError& e) {
      if (frames.size() == 1) throw;
      if (e.kind() != IssueKind::reference_tag_missing) {
        std::vector<Issue> named = e.issues();
        for (Issue& issue : named) issue.message = "image " + std::to_string(f + 1) + ": " + issue.message;
        throw PerceptionError(named);
      }
      if (!first_failure) first_failure = e;
    }
  }
  if (found.empty()) throw *first_failure;
  const FusedTableFrame fused = fuse_table_frames(found);
  table_frame = found.front();
  table_frame->pose = fused.pose;
  return fused.pose;
}

}  // namespace

Perception read_frames(const std::vector<std::vector<TagDetection>>& frames,
                       const articulated::ObjectDescription& object, const CameraDescription& camera,
                       const PerceptionOptions& options) {
  if (frames.empty()) throw std::invalid_argument("no image to read");
  check_inputs(object, options);
  const std::size_t n = object.object.num_links();
  IssueList issues;
  Perception result;
  result.granularity_deg = options.granularity_deg;
  result.model = options.model;
  result.frames = frames.size();
  result.detections = frames.back();
  result.camera_pose = camera_pose_for_frames(frames, object, camera, result.table_frame);

  std::vector<std::vector<LinkReading>> per_link(n);
  std::vector<bool> refused(n, false);
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const std::string prefix = frames.size() > 1 ? "image " + std::to_string(f + 1) + ": " : "";
    const FrameReadings frame = measure_frame(frames[f], object, camera, result.camera_pose, options, prefix, issues);
    for (std::size_t i = 0; i < n; ++i) {
      if (frame.links[i] && !frame.refused[i]) per_link[i].push_back(*frame.links[i]);
      refused[i] = refused[i] || frame.refused[i];
    }
  }

  std::vector<bool> readable(n, false);
  result.links.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    LinkReading& reading = result.links[i];
    reading.link = i + 1;
    reading.tag_id = object.tags[i].tag_id;
    if (per_link[i].empty()) {
      if (refused[i]) continue;  // already reported
      const bool held =
          std::find(options.held_links.begin(), options.held_links.end(), i + 1) != options.held_links.end();
      const std::string in = frames.size() > 1 ? " in any of the " + std::to_string(frames.size()) + " images" : "";
      if (held)
        issues.error(IssueKind::tag_occluded, reading.tag_id, i + 1,
                     "tag " + std::to_string(reading.tag_id) + " of " + link_name(i + 1) +
                         " is hidden (the link is held): look again once the gripper has moved");
      else
        issues.error(IssueKind::tag_missing, reading.tag_id, i + 1,
                     "tag " + std::to_string(reading.tag_id) + " of " + link_name(i + 1) + " was not found" + in);
      continue;
    }
    const std::size_t before = issues.size();
    reading = fuse_link(per_link[i], options, issues);
    readable[i] = issues.size() == before;
    const double heading = reading.absolute_deg + object.object.base.theta_deg;
    reading.joint_upstream = along(reading.tag_position, heading + 180, object.tags[i].offset_m);
    reading.joint_downstream = along(reading.joint_upstream, heading, object.object.link_lengths[i]);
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
                     "joint j1 of link l1 is " + detail::fixed(reading.joint_gap_m * 1000, 0) +
                         " mm from the object's base (limit " + detail::fixed(options.max_base_offset_m * 1000, 0) +
                         " mm)");
      continue;
    }
    if (!readable[i - 1]) continue;
    reading.joint_gap_m = distance(reading.joint_upstream, result.links[i - 1].joint_downstream);
    if (reading.joint_gap_m > options.max_joint_gap_m)
      issues.error(IssueKind::broken_chain, reading.tag_id, i + 1,
                   "joint j" + std::to_string(i + 1) + " between link l" + std::to_string(i) + " and link l" +
                       std::to_string(i + 1) + " is broken: the links' ends are " +
                       detail::fixed(reading.joint_gap_m * 1000, 0) + " mm apart (limit " +
                       detail::fixed(options.max_joint_gap_m * 1000, 0) + " mm)");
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

Perception read_configuration(const std::vector<TagDetection>& detections, const articulated::ObjectDescription& object,
                              const CameraDescription& camera, const PerceptionOptions& options) {
  return read_frames({detections}, object, camera, options);
}

}  // namespace artiplan::perception
