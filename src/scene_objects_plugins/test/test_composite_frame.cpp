// CompositeFrame: approach (x level from A toward B, origin short of B) and hybrid (position of A,
// orientation of B), from scene objects, their parts or other frames, and layered.
#include <gtest/gtest.h>

#include "scene_test_support.h"

using namespace scene_objects_plugins;
using scene_test::feed;
using scene_test::raw;

namespace {
const Scene::Frame* find(const std::vector<Scene::Frame>& frames, const std::string& name) {
  for (const auto& frame : frames) {
    if (frame.object == name && frame.part.empty()) return &frame;
  }
  return nullptr;
}

// The robot's pelvis, as tf2 would give it: at (-1, 1, 0.9), turned 90 deg.
std::string pelvisLookup(const std::string& frame, Eigen::Isometry3d& pose) {
  if (frame != "pelvis") return "frame '" + frame + "' does not exist";
  pose = Eigen::Translation3d(-1, 1, 0.9) * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ());
  return "";
}

class CompositeFrameTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scene.setFrameLookup(pelvisLookup);
    t = feed(scene, 0.0, 0.5, {raw("sports_ball", 0.9, 2.0, 1.0, 0.8), raw("cup", 0.9, 1.0, 0.0, 0.8)});
    ASSERT_EQ(scene.setupObject("DetectedObject", "ball", R"({"detectionClass": "sports_ball"})", t), "");
    ASSERT_EQ(scene.setupObject("DetectedObject", "cup", R"({"detectionClass": "cup"})", t), "");
  }
  Scene scene{builtinObjectTypes()};
  double t = 0.0;
};
}  // namespace

TEST_F(CompositeFrameTest, ApproachFacesFromAToBStoppingShort) {
  ASSERT_EQ(scene.setupObject("CompositeFrame", "approach",
                              R"({"mode": "approach", "frameA": "cup", "frameB": "scene/ball", "distance": 0.5})", t),
            "");
  const auto frames = scene.frames();
  const auto* approach = find(frames, "approach");
  ASSERT_NE(approach, nullptr);
  const Eigen::Vector3d x = approach->pose_in_world.linear().col(0);
  EXPECT_NEAR(x.x(), std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(x.y(), std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(approach->pose_in_world.linear().col(2).z(), 1.0, 1e-12);  // level
  const Eigen::Vector3d origin = approach->pose_in_world.translation();
  EXPECT_NEAR((origin - Eigen::Vector3d(2.0, 1.0, 0.8)).norm(), 0.5, 1e-9);
  EXPECT_NEAR(origin.x(), 2.0 - 0.5 * std::sqrt(0.5), 1e-9);
}

TEST_F(CompositeFrameTest, HybridTakesPositionOfAOrientationOfB) {
  ASSERT_EQ(
      scene.setupObject("CompositeFrame", "hybrid", R"({"mode": "hybrid", "frameA": "ball", "frameB": "pelvis"})", t),
      "");
  const auto frames = scene.frames();
  const auto* hybrid = find(frames, "hybrid");
  ASSERT_NE(hybrid, nullptr);
  EXPECT_TRUE(hybrid->pose_in_world.translation().isApprox(Eigen::Vector3d(2.0, 1.0, 0.8)));
  EXPECT_NEAR(hybrid->pose_in_world.linear().col(0).y(), 1.0, 1e-12);  // the pelvis's x: world y
}

TEST_F(CompositeFrameTest, CompositesOfCompositesFollowTheirSources) {
  ASSERT_EQ(
      scene.setupObject("CompositeFrame", "hybrid", R"({"mode": "hybrid", "frameA": "ball", "frameB": "pelvis"})", t),
      "");
  ASSERT_EQ(scene.setupObject("CompositeFrame", "stance",
                              R"({"mode": "approach", "frameA": "pelvis", "frameB": "hybrid", "distance": 1.0})", t),
            "");
  t = feed(scene, t + 0.1, t + 1.0, {raw("sports_ball", 0.9, 2.0, 1.3, 0.8), raw("cup", 0.9, 1.0, 0.0, 0.8)});
  // The ball moved 0.3 m along y; the filter has caught up to within a millimeter.
  const auto frames = scene.frames();
  const auto* stance = find(frames, "stance");
  ASSERT_NE(stance, nullptr);
  // From the pelvis (-1, 1) toward (2, ~1.3): origin 1 m short of the hybrid's position.
  const Eigen::Vector3d hybrid = find(frames, "hybrid")->pose_in_world.translation();
  EXPECT_NEAR(hybrid.y(), 1.3, 1e-3);
  EXPECT_NEAR((stance->pose_in_world.translation() - hybrid).norm(), 1.0, 1e-9);
  // Its stamp is its older source's: the ball's (the pelvis counts as now).
  std::string reason;
  EXPECT_TRUE(scene.objectReady("stance", t + 0.08, reason)) << reason;
  EXPECT_FALSE(scene.objectReady("stance", t + 1.5, reason));
  EXPECT_EQ(reason, "scene object 'stance' is stale for 1.5 s (timeout 1.0 s)");
}

TEST_F(CompositeFrameTest, RefusesMissingSourcesDegenerateApproachesAndCycles) {
  EXPECT_EQ(scene.setupObject("CompositeFrame", "c", R"({"mode": "approach", "frameA": "door", "frameB": "ball"})", t),
            "cannot set up CompositeFrame 'c': frameA: no scene object 'door', and frame 'door' does not exist");
  EXPECT_EQ(scene.setupObject("CompositeFrame", "c", R"({"mode": "approach", "frameA": "ball", "frameB": "ball"})", t),
            "cannot set up CompositeFrame 'c': 'ball' and 'ball' are 0.0000 m apart on the floor: no approach "
            "direction");
  EXPECT_EQ(scene.setupObject("CompositeFrame", "c", R"({"mode": "hybrid", "frameA": "c", "frameB": "ball"})", t),
            "'c' cannot derive from 'c', which derives from it");
  ASSERT_EQ(scene.setupObject("CompositeFrame", "a", R"({"mode": "hybrid", "frameA": "cup", "frameB": "ball"})", t),
            "");
  ASSERT_EQ(scene.setupObject("CompositeFrame", "b", R"({"mode": "hybrid", "frameA": "a", "frameB": "ball"})", t), "");
  // Re-setting a up from b would close a loop.
  EXPECT_EQ(scene.setupObject("CompositeFrame", "a", R"({"mode": "hybrid", "frameA": "b", "frameB": "ball"})", t),
            "'a' cannot derive from 'b', which derives from it");
  EXPECT_EQ(scene.deleteObject("a"), "'a' is a source of 'b': delete that first");
}
