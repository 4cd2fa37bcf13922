// The collision geometry file (format artiplan-collision, version 1): schema in docs/robot.md.
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "artiplan/robot/collision.hpp"
#include "artiplan/robot/urdf.hpp"

namespace artiplan::robot {

namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& source, const std::string& where, const std::string& what) {
  throw RobotModelError(source + ": " + where + ": " + what);
}

Eigen::Vector3d vector3(const json& value, const std::string& source, const std::string& where) {
  if (!value.is_array() || value.size() != 3) fail(source, where, "expected an array of 3 numbers");
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    if (!value[static_cast<std::size_t>(i)].is_number()) fail(source, where, "expected numbers");
    v[i] = value[static_cast<std::size_t>(i)].get<double>();
    if (!std::isfinite(v[i])) fail(source, where, "expected finite numbers");
  }
  return v;
}

double positive_number(const json& value, const std::string& source, const std::string& where) {
  if (!value.is_number() || !(value.get<double>() > 0)) fail(source, where, "expected a positive number");
  return value.get<double>();
}

/// URDF convention: rotation = Rz(yaw)·Ry(pitch)·Rx(roll).
Eigen::Matrix3d rpy_matrix(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

CollisionShape read_shape(const json& value, const std::string& source, const std::string& where, bool in_arm) {
  if (!value.is_object()) fail(source, where, "expected an object");
  for (const auto& [key, ignored] : value.items())
    if (key != "name" && key != "frame" && key != "box" && key != "cylinder" && key != "sphere" && key != "xyz" &&
        key != "rpy" && key != "finger" && key != "body")
      fail(source, where + "." + key, "unknown field");
  CollisionShape shape;
  if (!value.contains("name") || !value["name"].is_string() || value["name"].get<std::string>().empty())
    fail(source, where + ".name", "missing or not a string");
  shape.name = value["name"].get<std::string>();
  const std::string at = where + " (" + shape.name + ")";
  int kinds = 0;
  if (value.contains("box")) {
    ++kinds;
    shape.kind = CollisionShape::Kind::box;
    shape.size = vector3(value["box"], source, at + ".box");
    if (shape.size.minCoeff() <= 0) fail(source, at + ".box", "sizes must be positive");
  }
  if (value.contains("cylinder")) {
    ++kinds;
    shape.kind = CollisionShape::Kind::cylinder;
    const json& c = value["cylinder"];
    if (!c.is_array() || c.size() != 2) fail(source, at + ".cylinder", "expected [radius, length]");
    shape.size = {positive_number(c[0], source, at + ".cylinder"), positive_number(c[1], source, at + ".cylinder"), 0};
  }
  if (value.contains("sphere")) {
    ++kinds;
    shape.kind = CollisionShape::Kind::sphere;
    shape.size = {positive_number(value["sphere"], source, at + ".sphere"), 0, 0};
  }
  if (kinds != 1) fail(source, at, "needs exactly one of box, cylinder, sphere");
  if (in_arm) {
    if (!value.contains("frame") || !value["frame"].is_string()) fail(source, at + ".frame", "missing");
    shape.frame = value["frame"].get<std::string>();
  } else if (value.contains("frame")) {
    fail(source, at + ".frame", "body shapes are in the robot's base frame");
  }
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero(), rpy = Eigen::Vector3d::Zero();
  if (value.contains("xyz")) xyz = vector3(value["xyz"], source, at + ".xyz");
  if (value.contains("rpy")) rpy = vector3(value["rpy"], source, at + ".rpy");
  shape.offset.linear() = rpy_matrix(rpy);
  shape.offset.translation() = xyz;
  if (value.contains("finger")) {
    if (!value["finger"].is_number_integer() || std::abs(value["finger"].get<int>()) != 1)
      fail(source, at + ".finger", "expected 1 or -1");
    shape.finger = value["finger"].get<int>();
  }
  if (value.contains("body")) {
    if (!value["body"].is_boolean()) fail(source, at + ".body", "expected true or false");
    shape.body = value["body"].get<bool>();
  }
  return shape;
}

std::vector<CollisionShape> read_shapes(const json& value, const std::string& source, const std::string& where,
                                        bool in_arm) {
  if (!value.is_array()) fail(source, where, "expected an array");
  std::vector<CollisionShape> shapes;
  for (std::size_t i = 0; i < value.size(); ++i)
    shapes.push_back(read_shape(value[i], source, where + "[" + std::to_string(i) + "]", in_arm));
  return shapes;
}

}  // namespace

double CollisionShape::bounding_radius() const {
  switch (kind) {
    case Kind::box:
      return size.norm() / 2;
    case Kind::cylinder:
      return std::hypot(size.x(), size.y() / 2);
    case Kind::sphere:
      return size.x();
  }
  return 0;
}

CollisionGeometry parse_collision_geometry(const std::string& json_text, const std::string& source) {
  json document;
  try {
    document = json::parse(json_text);
  } catch (const json::parse_error& error) {
    throw RobotModelError(source + ": not valid JSON: " + error.what());
  }
  if (!document.is_object()) fail(source, "document", "expected an object");
  for (const auto& [key, ignored] : document.items())
    if (key != "format" && key != "version" && key != "robot" && key != "sources" && key != "tip_frames" &&
        key != "finger_travel" && key != "arm" && key != "fingertips" && key != "arm_arm_disabled" &&
        key != "self_enabled" && key != "body")
      fail(source, key, "unknown field");
  if (document.value("format", "") != "artiplan-collision") fail(source, "format", "expected \"artiplan-collision\"");
  if (!document.contains("version") || document["version"] != 1) fail(source, "version", "expected 1");
  CollisionGeometry geometry;
  geometry.robot = document.value("robot", "");
  if (document.contains("tip_frames")) {
    if (!document["tip_frames"].is_object()) fail(source, "tip_frames", "expected an object");
    for (const auto& [name, value] : document["tip_frames"].items()) {
      Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
      frame.translation() = vector3(value, source, "tip_frames." + name);
      geometry.tip_frames[name] = frame;
    }
  }
  if (document.contains("finger_travel")) {
    if (!document["finger_travel"].is_number() || document["finger_travel"].get<double>() < 0)
      fail(source, "finger_travel", "expected a number >= 0");
    geometry.finger_travel = document["finger_travel"].get<double>();
  }
  if (!document.contains("arm")) fail(source, "arm", "missing");
  geometry.arm = read_shapes(document["arm"], source, "arm", true);
  if (document.contains("fingertips")) {
    if (!document["fingertips"].is_object()) fail(source, "fingertips", "expected an object keyed by arm name");
    for (const auto& [arm, value] : document["fingertips"].items())
      geometry.fingertips[arm] = read_shapes(value, source, "fingertips." + arm, true);
  }
  if (document.contains("arm_arm_disabled")) {
    const json& pairs = document["arm_arm_disabled"];
    if (!pairs.is_array()) fail(source, "arm_arm_disabled", "expected an array of [name, name]");
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      const json& pair = pairs[i];
      if (!pair.is_array() || pair.size() != 2 || !pair[0].is_string() || !pair[1].is_string())
        fail(source, "arm_arm_disabled[" + std::to_string(i) + "]", "expected [name, name]");
      geometry.arm_arm_disabled.emplace_back(pair[0].get<std::string>(), pair[1].get<std::string>());
    }
  }
  if (document.contains("self_enabled")) {
    const json& pairs = document["self_enabled"];
    if (!pairs.is_array()) fail(source, "self_enabled", "expected an array of [name, name]");
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      const json& pair = pairs[i];
      if (!pair.is_array() || pair.size() != 2 || !pair[0].is_string() || !pair[1].is_string())
        fail(source, "self_enabled[" + std::to_string(i) + "]", "expected [name, name]");
      geometry.self_enabled.emplace_back(pair[0].get<std::string>(), pair[1].get<std::string>());
    }
  }
  if (document.contains("body")) geometry.body = read_shapes(document["body"], source, "body", false);
  return geometry;
}

CollisionGeometry load_collision_geometry(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RobotModelError("cannot read collision geometry " + path + ": " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  return parse_collision_geometry(text.str(), path);
}

}  // namespace artiplan::robot
