#include "artiplan/perception/camera.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "json_fields.hpp"

namespace artiplan::perception {
namespace {

using nlohmann::json;
using FieldReader = JsonFields;

double radians(double degrees) {
  return degrees * std::numbers::pi / 180.0;
}
double degrees(double radians) {
  return radians * 180.0 / std::numbers::pi;
}

CameraPose parse_pose(const FieldReader& pose, bool& from_reference_tag, double& reference_tag_size) {
  from_reference_tag = false;
  if (pose.has("from_reference_tag")) {
    const json& flag = pose.at("from_reference_tag");
    if (!flag.is_boolean()) pose.fail(pose.path_of("from_reference_tag"), "must be true or false");
    from_reference_tag = flag.get<bool>();
    if (pose.has("reference_tag_size_m")) reference_tag_size = pose.positive("reference_tag_size_m");
  }
  const bool has_look_at = pose.has("look_at");
  const bool has_position = pose.has("position");
  if (has_look_at && has_position) pose.fail(pose.path_of("look_at"), "and 'position' exclude each other");
  if (has_look_at) {
    const FieldReader look = pose.object("look_at");
    const cv::Vec3d up = look.has("up") ? look.vector3("up") : cv::Vec3d{0, 1, 0};
    try {
      return look_at(look.vector3("eye"), look.vector3("target"), up);
    } catch (const std::invalid_argument& e) {
      look.fail(pose.path_of("look_at"), e.what());
    }
  }
  if (has_position) {
    if (!pose.has("roll_pitch_yaw_deg"))
      pose.fail(pose.path_of("roll_pitch_yaw_deg"), "is missing (needed with 'position')");
    const cv::Vec3d rpy = pose.vector3("roll_pitch_yaw_deg");
    return from_roll_pitch_yaw(pose.vector3("position"), rpy[0], rpy[1], rpy[2]);
  }
  pose.fail(pose.path_of("look_at"),
            "is missing: give 'look_at', 'position' + 'roll_pitch_yaw_deg' or 'from_reference_tag'");
}

}  // namespace

CameraPose look_at(const cv::Vec3d& eye, const cv::Vec3d& target, const cv::Vec3d& up) {
  const cv::Vec3d forward = target - eye;
  if (cv::norm(forward) < 1e-12) throw std::invalid_argument("eye and target coincide");
  const cv::Vec3d z = cv::normalize(forward);
  const cv::Vec3d down = -(up - up.dot(z) * z);  // image y points down, against `up`
  if (cv::norm(down) < 1e-9) throw std::invalid_argument("up is parallel to the viewing direction");
  const cv::Vec3d y = cv::normalize(down);
  const cv::Vec3d x = y.cross(z);
  CameraPose pose;
  pose.rotation = cv::Matx33d(x[0], x[1], x[2], y[0], y[1], y[2], z[0], z[1], z[2]);
  pose.translation = -(pose.rotation * eye);
  return pose;
}

CameraPose from_roll_pitch_yaw(const cv::Vec3d& position, double roll_deg, double pitch_deg, double yaw_deg) {
  const double r = radians(roll_deg), p = radians(pitch_deg), y = radians(yaw_deg);
  const cv::Matx33d rx(1, 0, 0, 0, std::cos(r), -std::sin(r), 0, std::sin(r), std::cos(r));
  const cv::Matx33d ry(std::cos(p), 0, std::sin(p), 0, 1, 0, -std::sin(p), 0, std::cos(p));
  const cv::Matx33d rz(std::cos(y), -std::sin(y), 0, std::sin(y), std::cos(y), 0, 0, 0, 1);
  CameraPose pose;
  pose.rotation = (rz * ry * rx).t();
  pose.translation = -(pose.rotation * position);
  return pose;
}

double tilt_of(const CameraPose& pose) {
  const double down_component = -pose.rotation(2, 2);  // optical axis · (0, 0, -1)
  return degrees(std::acos(std::clamp(down_component, -1.0, 1.0)));
}

CameraPose with_tilt(const CameraPose& pose, double tilt_deg) {
  const cv::Vec3d centre = pose.centre_in_table();
  const cv::Vec3d axis(pose.rotation(2, 0), pose.rotation(2, 1), pose.rotation(2, 2));
  const cv::Vec3d image_down(pose.rotation(1, 0), pose.rotation(1, 1), pose.rotation(1, 2));
  if (axis[2] > -1e-6 || centre[2] <= 0)
    throw std::invalid_argument("the camera must be above the table and look down at it to be tilted");
  const cv::Vec3d target = centre + (-centre[2] / axis[2]) * axis;
  const double distance = cv::norm(centre - target);
  cv::Vec3d away(centre[0] - target[0], centre[1] - target[1], 0);
  if (cv::norm(away) < 1e-9) away = cv::Vec3d(image_down[0], image_down[1], 0);
  if (cv::norm(away) < 1e-9) away = cv::Vec3d(0, -1, 0);
  away = cv::normalize(away);
  const double t = radians(tilt_deg);
  const cv::Vec3d eye = target + distance * (std::sin(t) * away + std::cos(t) * cv::Vec3d(0, 0, 1));
  cv::Vec3d up(-image_down[0], -image_down[1], 0);
  if (cv::norm(up) < 1e-9) up = -away;
  return look_at(eye, target, up);
}

bool CameraDescription::has_distortion() const {
  for (double d : distortion)
    if (d != 0) return true;
  return false;
}

CameraDescription parse_camera_description(const std::string& json_text, const std::string& source_name) {
  json document;
  try {
    document = json::parse(json_text);
  } catch (const json::parse_error& e) {
    throw std::invalid_argument(source_name + ": not valid JSON: " + e.what());
  }
  const FieldReader top(document, source_name, "");
  CameraDescription camera;
  if (top.has("name")) {
    if (!top.at("name").is_string()) top.fail("name", "must be a string");
    camera.name = top.at("name").get<std::string>();
  }
  camera.width = top.positive_integer("width");
  camera.height = top.positive_integer("height");
  const FieldReader intrinsics = top.object("intrinsics");
  camera.fx = intrinsics.positive("fx");
  camera.fy = intrinsics.positive("fy");
  camera.cx = intrinsics.number("cx");
  camera.cy = intrinsics.number("cy");
  if (top.has("distortion")) {
    const FieldReader distortion = top.object("distortion");
    const char* names[] = {"k1", "k2", "p1", "p2", "k3"};
    for (int i = 0; i < 5; ++i) camera.distortion[i] = distortion.number_or(names[i], 0.0);
  }
  const FieldReader pose = top.object("pose");
  bool from_reference = false;
  if (pose.has("from_reference_tag") && !pose.has("look_at") && !pose.has("position")) {
    // Only the reference tag: no pose to render with, found at perception time.
    const json& flag = pose.at("from_reference_tag");
    if (!flag.is_boolean() || !flag.get<bool>())
      pose.fail("pose.from_reference_tag", "must be true when no 'look_at' or 'position' is given");
    camera.pose_from_reference_tag = true;
    if (pose.has("reference_tag_size_m")) camera.reference_tag_size_m = pose.positive("reference_tag_size_m");
  } else {
    camera.pose = parse_pose(pose, from_reference, camera.reference_tag_size_m);
    camera.pose_from_reference_tag = from_reference;
  }
  if (pose.has("reference_tags")) {
    camera.reference_tags = read_placed_tags(pose, "reference_tags", camera.reference_tag_size_m);
    try {
      check_placed_tags(camera.reference_tags, "ids");
    } catch (const std::invalid_argument& e) {
      pose.fail("pose.reference_tags", std::string("must not repeat a tag id (") + e.what() + ")");
    }
  }
  return camera;
}

CameraDescription load_camera_description(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument("cannot read camera file " + path);
  std::ostringstream text;
  text << in.rdbuf();
  return parse_camera_description(text.str(), path);
}

std::string write_camera_description(const CameraDescription& camera) {
  json document;
  if (!camera.name.empty()) document["name"] = camera.name;
  document["width"] = camera.width;
  document["height"] = camera.height;
  document["intrinsics"] = {{"fx", camera.fx}, {"fy", camera.fy}, {"cx", camera.cx}, {"cy", camera.cy}};
  if (camera.has_distortion())
    document["distortion"] = {{"k1", camera.distortion[0]},
                              {"k2", camera.distortion[1]},
                              {"p1", camera.distortion[2]},
                              {"p2", camera.distortion[3]},
                              {"k3", camera.distortion[4]}};
  json pose = json::object();
  if (camera.pose) {
    const cv::Matx33d r = camera.pose->rotation.t();  // table from camera
    const double yaw = degrees(std::atan2(r(1, 0), r(0, 0)));
    const double pitch = degrees(std::atan2(-r(2, 0), std::hypot(r(2, 1), r(2, 2))));
    const double roll = degrees(std::atan2(r(2, 1), r(2, 2)));
    const cv::Vec3d centre = camera.pose->centre_in_table();
    pose["position"] = {centre[0], centre[1], centre[2]};
    pose["roll_pitch_yaw_deg"] = {roll, pitch, yaw};
  }
  if (camera.pose_from_reference_tag) {
    pose["from_reference_tag"] = true;
    if (camera.reference_tag_size_m > 0) pose["reference_tag_size_m"] = camera.reference_tag_size_m;
  }
  if (!camera.reference_tags.empty()) {
    json tags = json::array();
    for (const PlacedTag& tag : camera.reference_tags) {
      json entry = {{"id", tag.id}, {"x", tag.x_m}, {"y", tag.y_m}, {"theta_deg", tag.theta_deg}};
      if (tag.size_m > 0) entry["size_m"] = tag.size_m;
      tags.push_back(entry);
    }
    pose["reference_tags"] = tags;
  }
  document["pose"] = pose;
  return document.dump(2) + "\n";
}

}  // namespace artiplan::perception
