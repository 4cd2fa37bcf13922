#pragma once
// The object description file (JSON), shared by perception, the robot module and the CLI.

#include <string>
#include <vector>

#include "artiplan/articulated/object.hpp"

namespace artiplan::articulated {

/// Where a link's tag sits: its id, and its centre along the link from the link's upstream joint (metres).
struct LinkTag {
  int tag_id = -1;
  double offset_m = 0;
};

struct ObjectDescription {
  std::string name;
  ArticulatedObject object;
  std::vector<LinkTag> tags;      ///< one per link, same order as object.link_lengths
  double tag_size_m = 0.04;       ///< edge of the tag's black square
  std::string tag_family = "tag36h11";
  int reference_tag_id = -1;      ///< a tag fixed on the table defining the table frame (l0), or -1
};

/// Parses the JSON text; throws std::invalid_argument with a message naming the field that is missing or wrong.
ObjectDescription parse_object_description(const std::string& json_text, const std::string& source_name);
ObjectDescription load_object_description(const std::string& path);
std::string write_object_description(const ObjectDescription& description);

}  // namespace artiplan::articulated
