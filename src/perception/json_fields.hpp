#pragma once
// Reading fields of the perception module's JSON files (camera, tag board), naming the file and the field's path in
// every error: "FILE: camera field 'intrinsics.cx' is missing".

#include <cmath>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "artiplan/perception/board.hpp"

namespace artiplan::perception {

using json = nlohmann::json;

// Reads fields of one JSON object, naming the file and the field's path in every error.
class JsonFields {
 public:
  JsonFields(const json& object, std::string source, std::string path, std::string kind = "camera")
      : object_(object), source_(std::move(source)), path_(std::move(path)), kind_(std::move(kind)) {
    if (!object_.is_object()) fail(path_.empty() ? "the top level" : path_, "must be a JSON object");
  }

  [[nodiscard]] bool has(const std::string& key) const { return object_.contains(key); }
  [[nodiscard]] std::string path_of(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

  [[nodiscard]] const json& at(const std::string& key) const {
    if (!has(key)) fail(path_of(key), "is missing");
    return object_.at(key);
  }

  [[nodiscard]] double number(const std::string& key) const {
    const json& value = at(key);
    if (!value.is_number()) fail(path_of(key), "must be a number");
    const double result = value.get<double>();
    if (!std::isfinite(result)) fail(path_of(key), "must be finite");
    return result;
  }
  [[nodiscard]] double positive(const std::string& key) const {
    const double value = number(key);
    if (value <= 0) fail(path_of(key), "must be positive");
    return value;
  }
  [[nodiscard]] double number_or(const std::string& key, double fallback) const {
    return has(key) ? number(key) : fallback;
  }
  [[nodiscard]] int positive_integer(const std::string& key) const {
    const json& value = at(key);
    if (!value.is_number_integer() || value.get<long long>() <= 0 || value.get<long long>() > 100000)
      fail(path_of(key), "must be a positive integer");
    return value.get<int>();
  }
  [[nodiscard]] cv::Vec3d vector3(const std::string& key) const {
    const json& value = at(key);
    if (!value.is_array() || value.size() != 3) fail(path_of(key), "must be an array of 3 numbers");
    cv::Vec3d result;
    for (int i = 0; i < 3; ++i) {
      if (!value[i].is_number()) fail(path_of(key), "must be an array of 3 numbers");
      result[i] = value[i].get<double>();
    }
    return result;
  }
  [[nodiscard]] JsonFields object(const std::string& key) const { return {at(key), source_, path_of(key), kind_}; }

  [[nodiscard]] const std::string& source() const { return source_; }
  [[nodiscard]] const std::string& kind() const { return kind_; }

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw std::invalid_argument(source_ + ": " + kind_ + " field '" + field + "' " + what);
  }

 private:
  const json& object_;
  std::string source_;
  std::string path_;
  std::string kind_;
};

/// The array `key` of `parent` as placed tags ({"id", "x", "y", "theta_deg" (default 0), "size_m"}); a missing
/// size is `default_size`. Defined in board.cpp.
std::vector<PlacedTag> read_placed_tags(const JsonFields& parent, const std::string& key, double default_size);

}  // namespace artiplan::perception
