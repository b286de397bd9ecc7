// DetectedObject: one stable persistent detection chosen by class and rule, then followed by id;
// frozen or live; its fields from the FieldSet declaration.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "scene_objects_plugins/detected_object.h"
#include "scene_test_support.h"

using namespace scene_objects_plugins;
using scene_test::feed;
using scene_test::raw;

namespace {
// Three balls on a table in front of the camera: left (y > 0), middle (nearest), right; and a cup.
const std::vector<RawDetection> kTable{raw("sports_ball", 0.80, 0.9, 0.3), raw("sports_ball", 0.70, 0.7, 0.0),
                                       raw("sports_ball", 0.95, 0.9, -0.3), raw("cup", 0.9, 0.8, 0.1)};

Eigen::Vector3d position(const Scene& scene, const std::string& name) {
  for (const auto& frame : scene.frames()) {
    if (frame.object == name && frame.part.empty()) return frame.pose_in_world.translation();
  }
  return Eigen::Vector3d::Constant(std::nan(""));
}
}  // namespace

TEST(DetectedObject, ChoosesByRule) {
  Scene scene(builtinObjectTypes());
  double t = feed(scene, 0.0, 1.0, kTable);
  const std::pair<const char*, double> expected_y[] = {
      {"nearest", 0.0}, {"most_confident", -0.3}, {"leftmost", 0.3}, {"rightmost", -0.3}};
  for (const auto& [rule, y] : expected_y) {
    std::string fields = std::string(R"({"detectionClass": "sports_ball", "rule": ")") + rule + "\"}";
    ASSERT_EQ(scene.setupObject("DetectedObject", rule, fields, t + 0.08), "") << rule;
    EXPECT_NEAR(position(scene, rule).y(), y, 1e-9) << rule;
  }
  std::string reason;
  EXPECT_TRUE(scene.objectReady("nearest", t + 0.08, reason)) << reason;
}

TEST(DetectedObject, RefusesWithoutAStableDetectionOfItsClass) {
  Scene scene(builtinObjectTypes());
  EXPECT_EQ(scene.setupObject("DetectedObject", "ball", R"({"detectionClass": "sports_ball"})", 0.0),
            "cannot set up DetectedObject 'ball': no stable sports_ball detection");
  scene.addDetections(0.0, {raw("sports_ball", 0.9, 1, 0)}, scene_test::cameraLookingAlongX(), 0.1);
  // Seen once: 0.5 Hz over the 2 s window, not yet stable.
  EXPECT_EQ(scene.setupObject("DetectedObject", "ball", R"({"detectionClass": "sports_ball"})", 0.1),
            "cannot set up DetectedObject 'ball': no stable sports_ball detection");
  EXPECT_EQ(scene.setupObject("DetectedObject", "ball", R"({"rule": "nearest"})", 0.1),
            "cannot set up DetectedObject 'ball': missing field 'detectionClass'");
  EXPECT_EQ(scene.setupObject("DetectedObject", "ball", R"({"detectionClass": "sports_ball", "rule": "tallest"})", 0.1),
            "cannot set up DetectedObject 'ball': field 'rule': 'tallest' is not one of: nearest, most_confident, "
            "leftmost, rightmost");
  EXPECT_TRUE(scene.objectNames().empty());
}

TEST(DetectedObject, LiveFollowsItsDetectionFrozenStays) {
  Scene scene(builtinObjectTypes());
  double t = feed(scene, 0.0, 0.5, {raw("sports_ball", 0.9, 1.0, 0.0)});
  ASSERT_EQ(scene.setupObject("DetectedObject", "live", R"({"detectionClass": "sports_ball"})", t), "");
  ASSERT_EQ(scene.setupObject("DetectedObject", "held", R"({"detectionClass": "sports_ball", "frozen": true})", t), "");
  t = feed(scene, t + 0.1, t + 1.5, {raw("sports_ball", 0.9, 1.2, 0.0)});
  EXPECT_NEAR(position(scene, "live").x(), 1.2, 1e-3);
  EXPECT_NEAR(position(scene, "held").x(), 1.0, 1e-9);
  // Another ball appears nearer: the live object keeps following its own.
  feed(scene, t + 0.1, t + 1.0, {raw("sports_ball", 0.9, 1.2, 0.0), raw("sports_ball", 0.9, 0.5, 0.0)});
  EXPECT_NEAR(position(scene, "live").x(), 1.2, 1e-3);
}

TEST(DetectedObject, DepthOffsetPushesAlongTheLineOfSight) {
  Scene scene(builtinObjectTypes());
  double t = feed(scene, 0.0, 0.5, {raw("sports_ball", 0.9, 1.0, 0.0, 1.5)});  // level with the camera
  ASSERT_EQ(scene.setupObject("DetectedObject", "ball", R"({"detectionClass": "sports_ball", "depthOffset": 0.1})", t),
            "");
  EXPECT_NEAR(position(scene, "ball").x(), 1.1, 1e-9);
  EXPECT_NEAR(position(scene, "ball").z(), 1.5, 1e-9);
}

TEST(DetectedObject, FieldsComeFromTheDeclaration) {
  DetectedObject object;
  object.setTypeName("DetectedObject");
  std::vector<std::string> names;
  for (const auto& field : object.fields().all()) names.push_back(field->name());
  EXPECT_EQ(names, (std::vector<std::string>{"name", "timeout", "frozen", "detectionClass", "rule", "depthOffset"}));
  auto problems = readObjectFields(
      object, nlohmann::ordered_json::parse(R"({"name": "b", "detectionClass": "cup", "depthOffset": 0.0304})"), true);
  EXPECT_TRUE(problems.empty());
  nlohmann::ordered_json out;
  writeObjectFields(object, out);
  EXPECT_EQ(out.dump(), R"({"type":"DetectedObject","name":"b","timeout":1.0,"frozen":false,)"
                        R"("detectionClass":"cup","rule":"nearest","depthOffset":0.03})");
}
