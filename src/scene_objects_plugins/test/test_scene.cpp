// The scene: privileged objects by name with their frames and stamps; stale objects say for how
// long; freeze, unfreeze, delete, clear; object definitions as JSON.
#include <gtest/gtest.h>

#include "scene_test_support.h"

using namespace scene_objects_plugins;
using scene_test::feed;
using scene_test::raw;

TEST(Scene, StaleObjectsSayForHowLong) {
  Scene scene(builtinObjectTypes());
  double t = feed(scene, 0.0, 0.5, {raw("sports_ball", 0.9, 1.0, 0.0)});
  ASSERT_EQ(scene.setupObject("DetectedObject", "ball", R"({"detectionClass": "sports_ball", "timeout": 1.0})", t), "");
  std::string reason;
  EXPECT_TRUE(scene.objectReady("ball", t + 0.9, reason)) << reason;
  scene.refresh(t + 2.3);
  EXPECT_FALSE(scene.objectReady("ball", t + 2.3, reason));
  // Not seen for 2.3 s: its detection was pruned, which the reason says too.
  EXPECT_EQ(reason, "scene object 'ball' is stale for 2.3 s (timeout 1.0 s): its sports_ball detection #1 is lost");
  EXPECT_FALSE(scene.objectReady("cup", t, reason));
  EXPECT_EQ(reason, "no scene object 'cup'");
  // The frame is still there, with its old stamp: publishers stamp it as it is.
  ASSERT_EQ(scene.frames().size(), 1u);
  EXPECT_DOUBLE_EQ(scene.frames()[0].stamp, t);
}

TEST(Scene, FrozenObjectsNeverGoStaleAndUnfreezingResumes) {
  Scene scene(builtinObjectTypes());
  double t = feed(scene, 0.0, 0.5, {raw("sports_ball", 0.9, 1.0, 0.0)});
  ASSERT_EQ(scene.setupObject("DetectedObject", "ball", R"({"detectionClass": "sports_ball"})", t), "");
  ASSERT_EQ(scene.setObjectFrozen("ball", true, t), "");
  t = feed(scene, t + 0.1, t + 1.0, {raw("sports_ball", 0.9, 1.3, 0.0)});
  std::string reason;
  EXPECT_TRUE(scene.objectReady("ball", t + 10.0, reason)) << reason;
  EXPECT_NEAR(scene.frames()[0].pose_in_world.translation().x(), 1.0, 1e-9);
  EXPECT_TRUE(scene.frames()[0].frozen);
  ASSERT_EQ(scene.setObjectFrozen("ball", false, t), "");
  EXPECT_NEAR(scene.frames()[0].pose_in_world.translation().x(), 1.3, 1e-3);
  EXPECT_EQ(scene.setObjectFrozen("cup", true, t), "no scene object 'cup'");
}

TEST(Scene, SetupReplacesDeleteAndClearRemove) {
  Scene scene(builtinObjectTypes());
  double t = feed(scene, 0.0, 0.5, {raw("sports_ball", 0.9, 1.0, 0.0), raw("cup", 0.9, 2.0, 0.0)});
  ASSERT_EQ(scene.setupObject("DetectedObject", "thing", R"({"detectionClass": "sports_ball"})", t), "");
  ASSERT_EQ(scene.setupObject("DetectedObject", "cup", R"({"detectionClass": "cup"})", t), "");
  ASSERT_EQ(scene.setupObject("DetectedObject", "thing", R"({"detectionClass": "cup"})", t), "");
  EXPECT_EQ(scene.objectNames(), (std::vector<std::string>{"thing", "cup"}));
  EXPECT_NEAR(scene.frames()[0].pose_in_world.translation().x(), 2.0, 1e-9);
  // A refused setup leaves the old object as it was.
  EXPECT_NE(scene.setupObject("DetectedObject", "thing", R"({"detectionClass": "bottle"})", t), "");
  EXPECT_NEAR(scene.frames()[0].pose_in_world.translation().x(), 2.0, 1e-9);
  EXPECT_EQ(scene.deleteObject("thing"), "");
  EXPECT_EQ(scene.deleteObject("thing"), "no scene object 'thing'");
  EXPECT_EQ(scene.objectNames(), (std::vector<std::string>{"cup"}));
  EXPECT_EQ(scene.clearObjects(), "");
  EXPECT_TRUE(scene.objectNames().empty());
  // Clearing the objects keeps the persistent detections.
  EXPECT_EQ(scene.persistentDetections(t).size(), 2u);
}

TEST(Scene, RefusesBadNamesTypesAndFields) {
  Scene scene(builtinObjectTypes());
  EXPECT_EQ(scene.setupObject("DetectedObject", "a/b", "{}", 0.0),
            "scene object name 'a/b' is not 1-64 letters, digits, '_' or '-'");
  EXPECT_EQ(
      scene.setupObject("DoorPanel", "door", "{}", 0.0),
      "unknown scene object type 'DoorPanel' (known: ApproachTable, CompositeFrame, DetectedObject, Door, DoorFrame)");
  EXPECT_EQ(scene.setupObject("DetectedObject", "b", "[1, 2]", 0.0), "the fields of 'b' are not a JSON object");
  EXPECT_EQ(scene.setupObject("DetectedObject", "b", "{\"detectionClass\": ", 0.0),
            "the fields of 'b' are not a JSON object");
  EXPECT_EQ(scene.setupObject("DetectedObject", "b", R"({"detectionClass": "cup", "colour": "red"})", 0.0),
            "cannot set up DetectedObject 'b': unknown field 'colour' for DetectedObject");
}

TEST(Scene, ObjectDefinitionsAreJson) {
  Scene scene(builtinObjectTypes());
  double t = feed(scene, 0.0, 0.5, {raw("sports_ball", 0.9, 1.0, 0.0)});
  ASSERT_EQ(scene.setupObject("DetectedObject", "ball", R"({"detectionClass": "sports_ball", "rule": "leftmost"})", t),
            "");
  EXPECT_EQ(scene.objectDefinitions(), R"([
  {
    "type": "DetectedObject",
    "name": "ball",
    "timeout": 1.0,
    "frozen": false,
    "detectionClass": "sports_ball",
    "rule": "leftmost",
    "depthOffset": 0.0
  }
])");
}

TEST(Scene, FrameIds) {
  EXPECT_EQ(sceneFrameId("door"), "scene/door");
  EXPECT_EQ(sceneFrameId("door", "hinge"), "scene/door/hinge");
}
