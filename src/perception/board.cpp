#include "artiplan/perception/board.hpp"

#include <fstream>
#include <set>
#include <sstream>

#include "artiplan/perception/tag_detector.hpp"
#include "json_fields.hpp"

namespace artiplan::perception {

std::vector<PlacedTag> read_placed_tags(const JsonFields& parent, const std::string& key, double default_size) {
  const json& list = parent.at(key);
  if (!list.is_array() || list.empty()) parent.fail(parent.path_of(key), "must be a non-empty array of tags");
  std::vector<PlacedTag> tags;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const JsonFields tag(list[i], parent.source(), parent.path_of(key) + "[" + std::to_string(i) + "]", parent.kind());
    PlacedTag placed;
    const json& id = tag.at("id");
    if (!id.is_number_integer() || id.get<long long>() < 0 || id.get<long long>() > 100000)
      tag.fail(tag.path_of("id"), "must be a non-negative integer");
    placed.id = id.get<int>();
    placed.x_m = tag.number("x");
    placed.y_m = tag.number("y");
    placed.theta_deg = tag.number_or("theta_deg", 0);
    placed.size_m = tag.has("size_m") ? tag.positive("size_m") : default_size;
    tags.push_back(placed);
  }
  return tags;
}

std::vector<PlacedTag> tag_grid(int rows, int columns, double tag_size_m, double pitch_m, int first_id) {
  std::vector<PlacedTag> tags;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < columns; ++c)
      tags.push_back({first_id + r * columns + c, (c - (columns - 1) / 2.0) * pitch_m, ((rows - 1) / 2.0 - r) * pitch_m,
                      0.0, tag_size_m});
  return tags;
}

void check_placed_tags(const std::vector<PlacedTag>& tags, const std::string& what) {
  std::set<int> ids;
  for (const PlacedTag& tag : tags) {
    if (!ids.insert(tag.id).second)
      throw std::invalid_argument(what + ": tag " + std::to_string(tag.id) + " appears twice");
  }
}

TagBoard parse_tag_board(const std::string& json_text, const std::string& source_name) {
  json document;
  try {
    document = json::parse(json_text);
  } catch (const json::parse_error& e) {
    throw std::invalid_argument(source_name + ": not valid JSON: " + e.what());
  }
  const JsonFields top(document, source_name, "", "board");
  TagBoard board;
  if (top.has("tag_family")) {
    if (!top.at("tag_family").is_string()) top.fail("tag_family", "must be a string");
    board.tag_family = top.at("tag_family").get<std::string>();
  }
  TagFamilyInfo family;
  try {
    family = tag_family_info(board.tag_family);
  } catch (const std::invalid_argument& e) {
    top.fail("tag_family", e.what());
  }
  if (!top.has("tags") && !top.has("grid")) top.fail("tags", "is missing: give 'tags', 'grid' or both");
  if (top.has("tags")) board.tags = read_placed_tags(top, "tags", 0);
  if (top.has("grid")) {
    const JsonFields grid = top.object("grid");
    const std::vector<PlacedTag> cells =
        tag_grid(grid.positive_integer("rows"), grid.positive_integer("columns"), grid.positive("tag_size_m"),
                 grid.positive("pitch_m"), static_cast<int>(grid.number_or("first_id", 0)));
    board.tags.insert(board.tags.end(), cells.begin(), cells.end());
  }
  for (const PlacedTag& tag : board.tags) {
    if (!(tag.size_m > 0)) top.fail("tags", "tag " + std::to_string(tag.id) + " needs a 'size_m'");
    if (tag.id >= family.code_count)
      top.fail("tags", "tag " + std::to_string(tag.id) + " is not in family " + board.tag_family);
  }
  try {
    check_placed_tags(board.tags, source_name);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string(e.what()) + " on the board");
  }
  // Tags (with their one-cell white margin) must not overlap.
  const double margin = static_cast<double>(family.total_width + 2) / family.width_at_border;
  for (std::size_t i = 0; i < board.tags.size(); ++i)
    for (std::size_t j = i + 1; j < board.tags.size(); ++j) {
      const PlacedTag &a = board.tags[i], &b = board.tags[j];
      const double reach = (a.size_m + b.size_m) * margin / 2;
      if (std::abs(a.x_m - b.x_m) < reach * 0.7 && std::abs(a.y_m - b.y_m) < reach * 0.7)
        throw std::invalid_argument(source_name + ": board tags " + std::to_string(a.id) + " and " +
                                    std::to_string(b.id) + " overlap");
    }
  return board;
}

TagBoard load_tag_board(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument("cannot read board file " + path);
  std::ostringstream text;
  text << in.rdbuf();
  return parse_tag_board(text.str(), path);
}

}  // namespace artiplan::perception
