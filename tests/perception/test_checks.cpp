// Each check of the reading triggered by a crafted scene.
#include <gtest/gtest.h>

#include <algorithm>

#include "artiplan/perception/perceive.hpp"
#include "artiplan/perception/render.hpp"
#include "fixtures.hpp"

namespace artiplan::perception {
namespace {

struct Outcome {
  bool threw = false;
  IssueKind kind = IssueKind::image_unreadable;
  std::string message;
  std::vector<Issue> issues;
};

Outcome perceive_scene(const Scene& scene, PerceptionOptions options = {},
                       const articulated::ObjectDescription& object = testing::three_links()) {
  const auto camera = testing::small_camera();
  const cv::Mat image = render_scene(scene, camera, testing::quick_render());
  Outcome outcome;
  try {
    outcome.issues = perceive(image, object, camera, options).issues;
  } catch (const PerceptionError& e) {
    outcome.threw = true;
    outcome.kind = e.kind();
    outcome.message = e.what();
    outcome.issues = e.issues();
  }
  return outcome;
}

Scene base_scene(const std::vector<double>& absolute = {0, 90, 0}) {
  return make_scene(testing::three_links(), absolute);
}

SceneTag& tag_with_id(Scene& scene, int id) {
  return *std::find_if(scene.tags.begin(), scene.tags.end(), [id](const SceneTag& t) { return t.id == id; });
}

TEST(Checks, CleanSceneHasNoIssue) {
  const Outcome o = perceive_scene(base_scene());
  EXPECT_FALSE(o.threw) << o.message;
  EXPECT_TRUE(o.issues.empty());
}

TEST(Checks, MissingTagNamesTagAndLink) {
  Scene scene = base_scene();
  scene.tags.erase(scene.tags.begin() + 1);  // tag 12 of l2
  const Outcome o = perceive_scene(scene);
  ASSERT_TRUE(o.threw);
  EXPECT_EQ(o.kind, IssueKind::tag_missing);
  EXPECT_NE(o.message.find("tag 12 of link l2 was not found"), std::string::npos) << o.message;
  EXPECT_EQ(o.issues.front().tag_id, 12);
  EXPECT_EQ(o.issues.front().link, 2u);
}

TEST(Checks, DuplicateIdIsAnError) {
  Scene scene = base_scene();
  SceneTag copy = tag_with_id(scene, 13);
  copy.pose = {-0.12, 0.15, 0};
  scene.tags.push_back(copy);
  const Outcome o = perceive_scene(scene);
  ASSERT_TRUE(o.threw);
  EXPECT_EQ(o.kind, IssueKind::duplicate_tag);
  EXPECT_NE(o.message.find("tag 13 of link l3 was seen 2 times"), std::string::npos) << o.message;
}

TEST(Checks, UnknownIdIsAWarningOrAnError) {
  Scene scene = base_scene();
  SceneTag stray;
  stray.id = 40;
  stray.size_m = 0.05;
  stray.pose = {-0.12, 0.15, 10};
  scene.tags.push_back(stray);
  const Outcome lenient = perceive_scene(scene);
  ASSERT_FALSE(lenient.threw) << lenient.message;
  ASSERT_EQ(lenient.issues.size(), 1u);
  EXPECT_EQ(lenient.issues[0].kind, IssueKind::unknown_tag);
  EXPECT_EQ(lenient.issues[0].severity, Severity::warning);
  EXPECT_NE(lenient.issues[0].message.find("tag 40"), std::string::npos);
  PerceptionOptions strict;
  strict.unknown_tag_is_error = true;
  const Outcome o = perceive_scene(scene, strict);
  ASSERT_TRUE(o.threw);
  EXPECT_EQ(o.kind, IssueKind::unknown_tag);
}

TEST(Checks, BrokenChainNamesTheJoint) {
  Scene scene = base_scene();
  for (SceneBar* bar : {&scene.bars[2]}) bar->start.x += 0.07;
  tag_with_id(scene, 13).pose.x += 0.07;
  const Outcome o = perceive_scene(scene);
  ASSERT_TRUE(o.threw);
  EXPECT_EQ(o.kind, IssueKind::broken_chain);
  EXPECT_NE(o.message.find("joint j3 between link l2 and link l3 is broken"), std::string::npos) << o.message;
  EXPECT_EQ(o.issues.front().link, 3u);
}

TEST(Checks, BaseOffsetCheckedWhenAsked) {
  auto object = testing::three_links();
  Scene scene = make_scene(object, {0, 90, 0});
  object.object.base.x -= 0.05;  // the object lies 5 cm from where its description puts it
  PerceptionOptions options;
  EXPECT_FALSE(perceive_scene(scene, options, object).threw);
  options.max_base_offset_m = 0.02;
  const Outcome o = perceive_scene(scene, options, object);
  ASSERT_TRUE(o.threw);
  EXPECT_EQ(o.kind, IssueKind::broken_chain);
  EXPECT_NE(o.message.find("joint j1 of link l1"), std::string::npos) << o.message;
}

TEST(Checks, AmbiguousAngleIsReportedNotRounded) {
  PerceptionOptions options;
  options.granularity_deg = 90;
  const Outcome o = perceive_scene(base_scene({0, 45, 90}), options);
  ASSERT_TRUE(o.threw);
  EXPECT_EQ(o.kind, IssueKind::ambiguous_angle);
  EXPECT_NE(o.message.find("link l2 orientation"), std::string::npos) << o.message;
  EXPECT_NE(o.message.find("ambiguous"), std::string::npos);
  EXPECT_EQ(o.issues.size(), 1u);
  // The basic model reads joint angles: j2 = 45 and j3 = 45 are both ambiguous.
  options.model = articulated::Model::basic;
  const Outcome basic = perceive_scene(base_scene({0, 45, 90}), options);
  ASSERT_TRUE(basic.threw);
  EXPECT_EQ(basic.issues.size(), 2u);
  EXPECT_NE(basic.message.find("joint j2 angle"), std::string::npos) << basic.message;
  EXPECT_NE(basic.message.find("joint j3 angle"), std::string::npos) << basic.message;
  // At 45 degrees the same scene is fine.
  options.granularity_deg = 45;
  EXPECT_FALSE(perceive_scene(base_scene({0, 45, 90}), options).threw);
}

TEST(Checks, TagOutOfThePlane) {
  Scene scene = base_scene();
  tag_with_id(scene, 12).tilt_deg = 50;
  const Outcome o = perceive_scene(scene);
  ASSERT_TRUE(o.threw);
  EXPECT_EQ(o.kind, IssueKind::out_of_plane);
  EXPECT_NE(o.message.find("tag 12 of link l2 is out of the table plane"), std::string::npos) << o.message;
}

TEST(Checks, ImageOfTheWrongSize) {
  const auto object = testing::three_links();
  const auto camera = testing::small_camera();
  try {
    perceive(cv::Mat(100, 100, CV_8UC1, cv::Scalar(128)), object, camera, {});
    FAIL() << "no error";
  } catch (const PerceptionError& e) {
    EXPECT_EQ(e.kind(), IssueKind::image_unreadable);
    EXPECT_NE(std::string(e.what()).find("100x100"), std::string::npos);
  }
  EXPECT_THROW(load_image(testing::data_path("no_such_image.png")), PerceptionError);
}

TEST(Checks, ReferenceTagMissing) {
  auto object = testing::three_links();
  object.reference_tag_id = 0;
  auto camera = testing::small_camera();
  const cv::Mat image = render_scene(base_scene(), camera, testing::quick_render());  // drawn without it
  camera.pose_from_reference_tag = true;
  try {
    perceive(image, object, camera, {});
    FAIL() << "no error";
  } catch (const PerceptionError& e) {
    EXPECT_EQ(e.kind(), IssueKind::reference_tag_missing);
    EXPECT_NE(std::string(e.what()).find("reference tag 0"), std::string::npos);
  }
  object.reference_tag_id = -1;
  EXPECT_THROW(perceive(image, object, camera, {}), std::invalid_argument);
}

TEST(Checks, AllFindingsAreReportedTogether) {
  Scene scene = base_scene();
  scene.tags.erase(scene.tags.begin());  // l1's tag
  SceneTag copy = tag_with_id(scene, 13);
  copy.pose = {-0.12, 0.15, 0};
  scene.tags.push_back(copy);
  const Outcome o = perceive_scene(scene);
  ASSERT_TRUE(o.threw);
  EXPECT_EQ(o.issues.size(), 2u);
  EXPECT_NE(o.message.find("tag 11 of link l1 was not found"), std::string::npos);
  EXPECT_NE(o.message.find("tag 13 of link l3 was seen 2 times"), std::string::npos);
}

}  // namespace
}  // namespace artiplan::perception
