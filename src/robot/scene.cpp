#include "artiplan/robot/scene.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <sstream>

namespace artiplan::robot {

using nlohmann::json;

std::vector<ArmSpec> Scene::baxter_arms() {
  // The untuck pose (baxter_tools tuck_arms.py): grippers above the table, pointing down. The right arm is
  // the mirror image: s0, e0, w0 and w2 negated.
  const double left[] = {-0.08, -1.0, -1.19, 1.94, 0.67, 1.03, -0.50};
  // The neutral pose (baxter_interface Limb.move_to_neutral), the same for both arms.
  const double neutral[] = {0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0};
  const double mirror[] = {-1, 1, -1, 1, -1, 1, -1};
  const char* joints[] = {"s0", "s1", "e0", "e1", "w0", "w1", "w2"};
  std::vector<ArmSpec> arms;
  for (const std::string side : {"left", "right"}) {
    ArmSpec arm{side, "base", side + "_gripper", {}, {}};
    // Pad gap = 2 × (inner face + finger travel 0.020833 when open); inner face 8 mm (paddle), 3.25 mm (half round).
    const double inner_face = side == "left" ? 0.008 : 0.00325;
    arm.jaw_closed = 2 * inner_face;
    arm.jaw_open = 2 * (inner_face + 0.020833);
    for (int i = 0; i < 7; ++i) {
      arm.start.emplace_back(side + "_" + joints[i], side == "left" ? left[i] : left[i] * mirror[i]);
      arm.park.emplace_back(side + "_" + joints[i], neutral[i]);
    }
    arms.push_back(std::move(arm));
  }
  return arms;
}

namespace {

/// Walks a JSON object, reporting missing/unknown/mistyped fields with their path.
class Reader {
 public:
  Reader(const json& value, std::string path, const std::string& source)
      : value_(value), path_(std::move(path)), source_(source) {
    if (!value_.is_object()) fail("expected an object");
  }

  [[noreturn]] void fail(const std::string& what, const std::string& field = "") const {
    const std::string where = field.empty() ? path_ : (path_.empty() ? field : path_ + "." + field);
    throw SceneError(source_ + ": " + (where.empty() ? std::string("scene") : where) + ": " + what);
  }

  void allow_only(std::initializer_list<const char*> fields) const {
    for (const auto& [key, ignored] : value_.items()) {
      bool known = false;
      for (const char* field : fields) known = known || key == field;
      if (!known) fail("unknown field", key);
    }
  }

  [[nodiscard]] bool has(const char* field) const { return value_.contains(field); }

  void number(const char* field, double& out) const {
    if (!has(field)) return;
    const json& value = value_.at(field);
    if (!value.is_number()) fail("expected a number", field);
    out = value.get<double>();
    if (!std::isfinite(out)) fail("expected a finite number", field);
  }

  void positive(const char* field, double& out) const {
    number(field, out);
    if (out <= 0) fail("must be positive", field);
  }

  [[nodiscard]] Reader object(const char* field) const {
    return Reader(value_.at(field), path_.empty() ? field : path_ + "." + field, source_);
  }

  void string(const char* field, std::string& out, bool required) const {
    if (!has(field)) {
      if (required) fail("missing", field);
      return;
    }
    if (!value_.at(field).is_string()) fail("expected a string", field);
    out = value_.at(field).get<std::string>();
    if (out.empty()) fail("must not be empty", field);
  }

  [[nodiscard]] const json& value() const { return value_; }
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] const std::string& source() const { return source_; }

 private:
  const json& value_;
  std::string path_;
  const std::string& source_;
};

ArmSpec read_arm(const Reader& reader) {
  reader.allow_only({"name", "base_link", "tip_link", "start", "park", "jaw"});
  ArmSpec arm;
  reader.string("name", arm.name, true);
  reader.string("base_link", arm.base_link, true);
  reader.string("tip_link", arm.tip_link, true);
  for (const char* pose : {"start", "park"}) {
    if (!reader.has(pose)) continue;
    const Reader joints = reader.object(pose);
    for (const auto& [joint, value] : joints.value().items()) {
      double angle = 0;
      joints.number(joint.c_str(), angle);
      (std::string(pose) == "start" ? arm.start : arm.park).emplace_back(joint, angle);
    }
  }
  if (reader.has("jaw")) {
    const Reader jaw = reader.object("jaw");
    jaw.allow_only({"closed", "open"});
    jaw.number("closed", arm.jaw_closed);
    jaw.positive("open", arm.jaw_open);
    if (arm.jaw_closed < 0 || arm.jaw_closed >= arm.jaw_open) jaw.fail("needs 0 <= closed < open");
  }
  return arm;
}

}  // namespace

Scene parse_scene(const std::string& json_text, const std::string& source_name) {
  json document;
  try {
    document = json::parse(json_text);
  } catch (const json::parse_error& error) {
    throw SceneError(source_name + ": not valid JSON: " + error.what());
  }
  const Reader root(document, "", source_name);
  root.allow_only({"table", "object_base", "grasp", "links", "arms"});
  Scene scene;
  if (root.has("table")) {
    const Reader table = root.object("table");
    table.allow_only({"x", "y", "z", "yaw_deg", "min_x", "max_x", "min_y", "max_y", "thickness"});
    table.number("x", scene.table.x);
    table.number("y", scene.table.y);
    table.number("z", scene.table.z);
    table.number("yaw_deg", scene.table.yaw_deg);
    table.number("min_x", scene.table.min_x);
    table.number("max_x", scene.table.max_x);
    table.number("min_y", scene.table.min_y);
    table.number("max_y", scene.table.max_y);
    table.positive("thickness", scene.table.thickness);
    if (scene.table.min_x >= scene.table.max_x || scene.table.min_y >= scene.table.max_y)
      table.fail("the table top needs min_x < max_x and min_y < max_y");
  }
  if (root.has("links")) {
    const Reader links = root.object("links");
    links.allow_only({"width", "height"});
    links.positive("width", scene.links.width);
    links.positive("height", scene.links.height);
  }
  if (root.has("object_base")) {
    const Reader base = root.object("object_base");
    base.allow_only({"x", "y", "theta_deg"});
    articulated::Pose2 pose;
    base.number("x", pose.x);
    base.number("y", pose.y);
    base.number("theta_deg", pose.theta_deg);
    scene.object_base = pose;
  }
  if (root.has("grasp")) {
    const Reader grasp = root.object("grasp");
    grasp.allow_only({"height", "approach_height", "arc_step_deg", "max_joint_step", "min_separation", "end_margin"});
    grasp.number("height", scene.grasp.height);
    grasp.positive("approach_height", scene.grasp.approach_height);
    grasp.positive("arc_step_deg", scene.grasp.arc_step_deg);
    grasp.positive("max_joint_step", scene.grasp.max_joint_step);
    grasp.number("min_separation", scene.grasp.min_separation);
    grasp.number("end_margin", scene.grasp.end_margin);
  }
  if (root.has("arms")) {
    const json& arms = document.at("arms");
    if (!arms.is_array() || arms.size() != 2)
      root.fail("expected an array of two arms (one holds, one rotates)", "arms");
    scene.arms.clear();
    for (std::size_t i = 0; i < arms.size(); ++i)
      scene.arms.push_back(read_arm(Reader(arms[i], "arms[" + std::to_string(i) + "]", source_name)));
    if (scene.arms[0].name == scene.arms[1].name) root.fail("the two arms need different names", "arms");
  }
  return scene;
}

Scene load_scene(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError("cannot read scene " + path + ": " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scene(text.str(), path);
}

std::string write_scene(const Scene& scene) {
  json document;
  document["table"] = {{"x", scene.table.x},
                       {"y", scene.table.y},
                       {"z", scene.table.z},
                       {"yaw_deg", scene.table.yaw_deg},
                       {"min_x", scene.table.min_x},
                       {"max_x", scene.table.max_x},
                       {"min_y", scene.table.min_y},
                       {"max_y", scene.table.max_y},
                       {"thickness", scene.table.thickness}};
  document["links"] = {{"width", scene.links.width}, {"height", scene.links.height}};
  if (scene.object_base)
    document["object_base"] = {
        {"x", scene.object_base->x}, {"y", scene.object_base->y}, {"theta_deg", scene.object_base->theta_deg}};
  document["grasp"] = {{"height", scene.grasp.height},
                       {"approach_height", scene.grasp.approach_height},
                       {"arc_step_deg", scene.grasp.arc_step_deg},
                       {"max_joint_step", scene.grasp.max_joint_step},
                       {"min_separation", scene.grasp.min_separation},
                       {"end_margin", scene.grasp.end_margin}};
  document["arms"] = json::array();
  for (const ArmSpec& arm : scene.arms) {
    json start = json::object(), park = json::object();
    for (const auto& [joint, value] : arm.start) start[joint] = value;
    for (const auto& [joint, value] : arm.park) park[joint] = value;
    document["arms"].push_back({{"name", arm.name},
                                {"base_link", arm.base_link},
                                {"tip_link", arm.tip_link},
                                {"start", start},
                                {"park", park},
                                {"jaw", {{"closed", arm.jaw_closed}, {"open", arm.jaw_open}}}});
  }
  return document.dump(2) + "\n";
}

}  // namespace artiplan::robot
