#include "artiplan/articulated/object_file.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

namespace artiplan::articulated {

namespace {

using nlohmann::json;

// Every complaint names the file and the JSON path of the field, e.g. "obj.json: links[2].length_m: ...".
class FieldReader {
 public:
  explicit FieldReader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& message) const {
    throw std::invalid_argument(source_ + ": " + path + ": " + message);
  }

  const json& member(const json& object, const std::string& path, const char* key) const {
    const auto it = object.find(key);
    if (it == object.end()) fail(join(path, key), "missing");
    return *it;
  }

  void only_known(const json& object, const std::string& path, std::initializer_list<const char*> known) const {
    for (const auto& [key, value] : object.items()) {
      bool found = false;
      for (const char* k : known) found = found || key == k;
      if (!found) fail(join(path, key.c_str()), "unknown field");
    }
  }

  double number(const json& value, const std::string& path) const {
    if (!value.is_number()) fail(path, std::string("must be a number, got ") + value.type_name());
    const double v = value.get<double>();
    if (!std::isfinite(v)) fail(path, "must be finite");
    return v;
  }

  double positive(const json& value, const std::string& path) const {
    const double v = number(value, path);
    if (!(v > 0)) fail(path, "must be positive, got " + value.dump());
    return v;
  }

  int integer(const json& value, const std::string& path) const {
    if (!value.is_number_integer()) fail(path, std::string("must be an integer, got ") + value.dump());
    const auto v = value.get<long long>();
    if (v < 0 || v > 1000000) fail(path, "must be between 0 and 1000000, got " + value.dump());
    return static_cast<int>(v);
  }

  std::string text(const json& value, const std::string& path) const {
    if (!value.is_string() || value.get<std::string>().empty())
      fail(path, std::string("must be a non-empty string, got ") + value.dump());
    return value.get<std::string>();
  }

  static std::string join(const std::string& path, const char* key) { return path.empty() ? key : path + "." + key; }

 private:
  std::string source_;
};

}  // namespace

ObjectDescription parse_object_description(const std::string& json_text, const std::string& source_name) {
  json document;
  try {
    document = json::parse(json_text);
  } catch (const json::parse_error& e) {
    // what() reads "[json.exception.parse_error.101] parse error at line L, column C: ..."; keep the useful part.
    std::string detail = e.what();
    if (const auto bracket = detail.find("] "); bracket != std::string::npos) detail.erase(0, bracket + 2);
    throw std::invalid_argument(source_name + ": not valid JSON: " + detail);
  }
  const FieldReader read(source_name);
  if (!document.is_object()) read.fail("(top level)", "must be a JSON object");
  read.only_known(document, "", {"name", "tag_family", "tag_size_m", "base", "reference_tag_id", "links"});

  ObjectDescription d;
  d.name = read.text(read.member(document, "", "name"), "name");
  d.tag_family = read.text(read.member(document, "", "tag_family"), "tag_family");
  d.tag_size_m = read.positive(read.member(document, "", "tag_size_m"), "tag_size_m");

  const json& base = read.member(document, "", "base");
  if (!base.is_object()) read.fail("base", "must be an object {\"x\": m, \"y\": m, \"theta_deg\": deg}");
  read.only_known(base, "base", {"x", "y", "theta_deg"});
  d.object.base.x = read.number(read.member(base, "base", "x"), "base.x");
  d.object.base.y = read.number(read.member(base, "base", "y"), "base.y");
  d.object.base.theta_deg = read.number(read.member(base, "base", "theta_deg"), "base.theta_deg");

  std::set<int> used_ids;
  if (const auto it = document.find("reference_tag_id"); it != document.end()) {
    d.reference_tag_id = read.integer(*it, "reference_tag_id");
    used_ids.insert(d.reference_tag_id);
  }

  const json& links = read.member(document, "", "links");
  if (!links.is_array() || links.empty()) read.fail("links", "must be a non-empty array of links");
  for (std::size_t i = 0; i < links.size(); ++i) {
    const std::string path = "links[" + std::to_string(i) + "]";
    const json& entry = links[i];
    if (!entry.is_object()) read.fail(path, "must be an object {\"length_m\", \"tag_id\", \"tag_offset_m\"}");
    read.only_known(entry, path, {"length_m", "tag_id", "tag_offset_m"});
    const double length = read.positive(read.member(entry, path, "length_m"), path + ".length_m");
    LinkTag tag;
    tag.tag_id = read.integer(read.member(entry, path, "tag_id"), path + ".tag_id");
    tag.offset_m = read.number(read.member(entry, path, "tag_offset_m"), path + ".tag_offset_m");
    if (tag.offset_m < 0 || tag.offset_m > length)
      read.fail(path + ".tag_offset_m", "must lie on the link, between 0 and its length " + std::to_string(length));
    if (!used_ids.insert(tag.tag_id).second)
      read.fail(path + ".tag_id", "tag " + std::to_string(tag.tag_id) + " is used twice");
    d.object.link_lengths.push_back(length);
    d.tags.push_back(tag);
  }
  return d;
}

ObjectDescription load_object_description(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument("cannot read object file " + path + ": " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  return parse_object_description(text.str(), path);
}

std::string write_object_description(const ObjectDescription& description) {
  nlohmann::ordered_json document;  // keeps the fields in the documented order
  document["name"] = description.name;
  document["tag_family"] = description.tag_family;
  document["tag_size_m"] = description.tag_size_m;
  document["base"] = {{"x", description.object.base.x},
                      {"y", description.object.base.y},
                      {"theta_deg", description.object.base.theta_deg}};
  if (description.reference_tag_id >= 0) document["reference_tag_id"] = description.reference_tag_id;
  auto links = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < description.object.link_lengths.size(); ++i) {
    const LinkTag tag = i < description.tags.size() ? description.tags[i] : LinkTag{};
    links.push_back(nlohmann::ordered_json{
        {"length_m", description.object.link_lengths[i]}, {"tag_id", tag.tag_id}, {"tag_offset_m", tag.offset_m}});
  }
  document["links"] = links;
  return document.dump(2) + "\n";
}

}  // namespace artiplan::articulated
