// The object description file: parsing, errors that name the field, writing.

#include <gtest/gtest.h>

#include "artiplan/articulated/object_file.hpp"

namespace artiplan::articulated {
namespace {

const std::string minimal = R"({
  "name": "three", "tag_family": "tag36h11", "tag_size_m": 0.05,
  "base": {"x": 0, "y": 0, "theta_deg": 0},
  "links": [{"length_m": 0.4, "tag_id": 3, "tag_offset_m": 0.2},
            {"length_m": 0.4, "tag_id": 4, "tag_offset_m": 0.2},
            {"length_m": 0.4, "tag_id": 5, "tag_offset_m": 0.2}]
})";

std::string error_of(const std::string& text) {
  try {
    parse_object_description(text, "obj.json");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

std::string with(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos)
    ADD_FAILURE() << "fixture has no " << from;
  else
    text.replace(at, from.size(), to);
  return text;
}

TEST(ObjectFile, ReadsTheBundledExample) {
  const ObjectDescription d =
      load_object_description(std::string(ARTIPLAN_TEST_DATA_DIR) + "/articulated/wooden-7.json");
  EXPECT_EQ(d.name, "wooden-7");
  EXPECT_EQ(d.object.num_links(), 7u);
  EXPECT_DOUBLE_EQ(d.object.link_lengths[6], 0.2);
  EXPECT_DOUBLE_EQ(d.object.base.x, 0.55);
  EXPECT_DOUBLE_EQ(d.object.base.theta_deg, 90);
  ASSERT_EQ(d.tags.size(), 7u);
  EXPECT_EQ(d.tags[3].tag_id, 4);
  EXPECT_DOUBLE_EQ(d.tags[3].offset_m, 0.1);
  EXPECT_EQ(d.reference_tag_id, 0);
  EXPECT_EQ(d.tag_family, "tag36h11");
  EXPECT_DOUBLE_EQ(d.tag_size_m, 0.04);
}

TEST(ObjectFile, ReferenceTagIsOptional) {
  EXPECT_EQ(parse_object_description(minimal, "m").reference_tag_id, -1);
}

TEST(ObjectFile, WriteThenParseGivesTheSameDescription) {
  ObjectDescription d = parse_object_description(minimal, "m");
  d.reference_tag_id = 9;
  d.object.base = Pose2{0.125, -0.5, 33.5};
  const ObjectDescription again = parse_object_description(write_object_description(d), "written");
  EXPECT_EQ(again.name, d.name);
  EXPECT_EQ(again.object.link_lengths, d.object.link_lengths);
  EXPECT_DOUBLE_EQ(again.object.base.theta_deg, 33.5);
  EXPECT_EQ(again.reference_tag_id, 9);
  ASSERT_EQ(again.tags.size(), 3u);
  EXPECT_EQ(again.tags[2].tag_id, 5);
  EXPECT_EQ(again.tag_size_m, d.tag_size_m);
}

TEST(ObjectFile, ErrorsNameTheFileAndTheField) {
  EXPECT_EQ(error_of(with(minimal, R"("name": "three", )", "")), "obj.json: name: missing");
  EXPECT_EQ(error_of(with(minimal, R"("length_m": 0.4, "tag_id": 4)", R"("tag_id": 4)")),
            "obj.json: links[1].length_m: missing");
  EXPECT_EQ(error_of(with(minimal, R"("length_m": 0.4, "tag_id": 5)", R"("length_m": -1, "tag_id": 5)")),
            "obj.json: links[2].length_m: must be positive, got -1");
  EXPECT_EQ(error_of(with(minimal, R"("tag_id": 4)", R"("tag_id": 3)")),
            "obj.json: links[1].tag_id: tag 3 is used twice");
  EXPECT_EQ(error_of(with(minimal, R"("tag_id": 4)", R"("tag_id": "4")")),
            "obj.json: links[1].tag_id: must be an integer, got \"4\"");
  EXPECT_EQ(error_of(with(minimal, R"("theta_deg": 0)", R"("theta": 0)")), "obj.json: base.theta: unknown field");
  EXPECT_EQ(error_of(with(minimal, R"("tag_size_m": 0.05)", R"("tag_size_m": 0)")),
            "obj.json: tag_size_m: must be positive, got 0");
  EXPECT_NE(
      error_of(with(minimal, R"("tag_offset_m": 0.2}])", R"("tag_offset_m": 0.5}])")).find("links[2].tag_offset_m"),
      std::string::npos);
  EXPECT_EQ(error_of(with(minimal, R"("links": [)", R"("links": [], "x": [)")), "obj.json: x: unknown field");
  EXPECT_EQ(error_of("[1, 2]"), "obj.json: (top level): must be a JSON object");
  EXPECT_NE(error_of("{\"name\": ").find("obj.json: not valid JSON: parse error at line 1"), std::string::npos);
}

TEST(ObjectFile, ReferenceTagMustDifferFromLinkTags) {
  const std::string text = with(minimal, R"("name": "three",)", R"("name": "three", "reference_tag_id": 4,)");
  EXPECT_EQ(error_of(text), "obj.json: links[1].tag_id: tag 4 is used twice");
}

TEST(ObjectFile, UnreadableFile) {
  EXPECT_THROW(load_object_description("/nonexistent/object.json"), std::invalid_argument);
}

}  // namespace
}  // namespace artiplan::articulated
