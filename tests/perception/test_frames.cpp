// Several frames of one scene fused (median per link), unstable links, and tags hidden by a gripper.
#include <gtest/gtest.h>

#include "artiplan/perception/perceive.hpp"
#include "artiplan/perception/render.hpp"
#include "fixtures.hpp"

namespace artiplan::perception {
namespace {

std::vector<TagDetection> detect(const Scene& scene, std::uint64_t seed) {
  return TagDetector("tag36h11").detect(render_scene(scene, testing::small_camera(), testing::quick_render(3, seed)));
}

Scene without_tag(Scene scene, int id) {
  scene.tags.erase(std::remove_if(scene.tags.begin(), scene.tags.end(), [id](const SceneTag& t) { return t.id == id; }),
                   scene.tags.end());
  return scene;
}

TEST(Frames, MedianOfSeveralFrames) {
  const Scene scene = make_scene(testing::three_links(), {0, 90, 180});
  const std::vector<std::vector<TagDetection>> frames{detect(scene, 1), detect(scene, 2), detect(scene, 3)};
  const Perception p = read_frames(frames, testing::three_links(), testing::small_camera(), {});
  EXPECT_EQ(p.frames, 3u);
  EXPECT_EQ(p.configuration_steps, (std::vector<int>{0, 1, 2}));
  for (const LinkReading& l : p.links) {
    EXPECT_EQ(l.frames_seen, 3u);
    EXPECT_LT(l.spread_deg, 1.0);
  }
  EXPECT_NE(format_link_table(p).find("median of 3 images"), std::string::npos);
}

TEST(Frames, ALinkThatMovedIsUnstableNotPicked) {
  const auto object = testing::three_links();
  std::vector<std::vector<TagDetection>> frames{detect(make_scene(object, {0, 90, 180}), 1),
                                                detect(make_scene(object, {0, 90, 180}), 2),
                                                detect(make_scene(object, {0, 90, 160}), 3)};
  try {
    read_frames(frames, object, testing::small_camera(), {});
    FAIL() << "no error";
  } catch (const PerceptionError& e) {
    EXPECT_EQ(e.kind(), IssueKind::unstable_link);
    EXPECT_EQ(e.issues().front().link, 3u);
    EXPECT_NE(std::string(e.what()).find("link l3 is unstable over 3 frames"), std::string::npos) << e.what();
  }
}

TEST(Frames, AHiddenHeldLinkIsOcclusion) {
  const auto object = testing::three_links();
  const Scene scene = make_scene(object, {0, 90, 180});
  const auto hidden = detect(without_tag(scene, 12), 1);
  PerceptionOptions options;
  try {
    read_configuration(hidden, object, testing::small_camera(), options);
    FAIL() << "no error";
  } catch (const PerceptionError& e) {
    EXPECT_EQ(e.kind(), IssueKind::tag_missing);
    EXPECT_FALSE(e.only_occlusion());
  }
  options.held_links = {2};
  try {
    read_configuration(hidden, object, testing::small_camera(), options);
    FAIL() << "no error";
  } catch (const PerceptionError& e) {
    EXPECT_EQ(e.kind(), IssueKind::tag_occluded);
    EXPECT_TRUE(e.only_occlusion());
    EXPECT_EQ(e.occluded_links(), (std::vector<std::size_t>{2}));
    EXPECT_NE(std::string(e.what()).find("tag 12 of link l2 is hidden"), std::string::npos) << e.what();
  }
  // Seen in another frame: read from that one.
  const Perception p = read_frames({hidden, detect(scene, 2)}, object, testing::small_camera(), options);
  EXPECT_EQ(p.links[1].frames_seen, 1u);
  EXPECT_EQ(p.links[0].frames_seen, 2u);
  EXPECT_EQ(p.configuration_steps, (std::vector<int>{0, 1, 2}));
  options.held_links = {4};
  EXPECT_THROW(read_configuration(hidden, object, testing::small_camera(), options), std::invalid_argument);
}

TEST(Frames, FramesWithoutTheReferenceTagUseTheOthers) {
  auto object = testing::three_links();
  object.reference_tag_id = 0;
  object.object.base = {0.0, 0.1, 0};
  auto camera = testing::small_camera();
  camera.reference_tag_size_m = 0.08;
  const Scene scene = make_scene(object, {0, 270, 0}, 0.08);
  const auto with_reference = TagDetector("tag36h11").detect(render_scene(scene, camera, testing::quick_render(2, 5)));
  const auto without_reference =
      TagDetector("tag36h11").detect(render_scene(without_tag(scene, 0), camera, testing::quick_render(2, 6)));
  camera.pose_from_reference_tag = true;
  camera.pose.reset();
  PerceptionOptions options;
  const Perception p = read_frames({without_reference, with_reference}, object, camera, options);
  EXPECT_EQ(p.configuration_steps, (std::vector<int>{0, 3, 0}));
  try {
    read_frames({without_reference, without_reference}, object, camera, options);
    FAIL() << "no error";
  } catch (const PerceptionError& e) {
    EXPECT_EQ(e.kind(), IssueKind::reference_tag_missing);
  }
}

}  // namespace
}  // namespace artiplan::perception
