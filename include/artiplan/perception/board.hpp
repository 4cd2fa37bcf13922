#pragma once
// Tags at known places on a plane: the reference tags that define the table frame (one at the origin, four corner
// tags, a board of tags), and the tag board shown to the camera to calibrate its intrinsics.

#include <string>
#include <vector>

namespace artiplan::perception {

/// A tag lying at a known pose on a plane (the table, or a board): its centre, the heading of its drawn x axis
/// (counter-clockwise from the plane's x axis) and the edge of its black square.
struct PlacedTag {
  int id = -1;
  double x_m = 0, y_m = 0;
  double theta_deg = 0;
  double size_m = 0;  ///< 0: a default given by the context (the reference tag size, or the object's tag size)
};

/// A calibration board: a tag family and the tags' places in the board's own plane frame (metres, z = 0).
struct TagBoard {
  std::string tag_family = "tag36h11";
  std::vector<PlacedTag> tags;
};

/// A regular grid of `rows` × `columns` tags, `pitch_m` between centres, centred on the board's origin, ids
/// `first_id` onwards row by row from the top-left (the row of largest y).
std::vector<PlacedTag> tag_grid(int rows, int columns, double tag_size_m, double pitch_m, int first_id);

/// Parses a board file:
///   {"tag_family": "tag36h11",
///    "tags": [{"id": 0, "x": 0.0, "y": 0.0, "theta_deg": 0, "size_m": 0.04}, ...],
///    "grid": {"rows": 3, "columns": 4, "tag_size_m": 0.04, "pitch_m": 0.06, "first_id": 0}}
/// ("tags", "grid" or both). Throws std::invalid_argument naming `source_name` and the field; also when an id is
/// repeated, two tags overlap, or an id is not in the family.
TagBoard parse_tag_board(const std::string& json_text, const std::string& source_name);
TagBoard load_tag_board(const std::string& path);

/// Throws std::invalid_argument naming `what` when two tags share an id.
void check_placed_tags(const std::vector<PlacedTag>& tags, const std::string& what);

}  // namespace artiplan::perception
