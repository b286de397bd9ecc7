// SceneAction through the real tree executor, with a scene injected in its RobotContext as the
// executor node does: setup (once, or retried until a detection is stable), freeze, unfreeze,
// delete, clear; failures carry the scene's reason; a process without a scene says so.
#include <gtest/gtest.h>

#include "scene_tree_run.h"
#include "scene_test_support.h"

using namespace behavior_core;
using scene_objects_plugins::Scene;
using scene_test::feed;
using scene_test::raw;

namespace {

using SceneActionRun = scene_test::SceneTreeRun;
using scene_test::lastLog;

const char* kSetupBall = R"({"type": "SceneAction", "name": "Setup ball", "operation": "setup",
  "objectName": "ball", "objectType": "DetectedObject", "objectFields": "{\"detectionClass\": \"sports_ball\"}"})";

}  // namespace

TEST(SceneAction, SetupFailsWithTheScenesReason) {
  Scene scene(scene_objects_plugins::builtinObjectTypes());
  SceneActionRun run(scene, kSetupBall);
  run.run(0.0, 1.0);
  EXPECT_TRUE(run.leaf(0).leaf.hasFailed);
  EXPECT_EQ(lastLog(run.leaf(0)), "cannot set up DetectedObject 'ball': no stable sports_ball detection");
}

TEST(SceneAction, SetupSucceedsOnceADetectionIsStable) {
  Scene scene(scene_objects_plugins::builtinObjectTypes());
  feed(scene, 0.0, 0.5, {raw("sports_ball", 0.9, 1.0, 0.0)});
  SceneActionRun run(scene, kSetupBall);
  run.run(0.6, 1.0);
  EXPECT_FALSE(run.leaf(0).leaf.hasFailed);
  EXPECT_EQ(scene.objectNames(), std::vector<std::string>{"ball"});
  EXPECT_EQ(lastLog(run.leaf(0)), "setup ball: done");
}

TEST(SceneAction, WaitTimeoutRetriesWhilePerceptionCatchesUp) {
  Scene scene(scene_objects_plugins::builtinObjectTypes());
  std::string leaf = kSetupBall;
  leaf.insert(leaf.size() - 1, R"(, "waitTimeout": 2.0)");
  SceneActionRun run(scene, leaf);
  // The ball comes into view 1 s after the action starts.
  double end = run.run(0.0, 5.0, [&](double t) {
    if (t >= 1.0) scene.addDetections(t, {raw("sports_ball", 0.9, 1.0, 0.0)}, scene_test::cameraLookingAlongX(), t);
  });
  EXPECT_FALSE(run.leaf(0).leaf.hasFailed) << lastLog(run.leaf(0));
  EXPECT_EQ(scene.objectNames(), std::vector<std::string>{"ball"});
  EXPECT_LT(end, 1.5);
}

TEST(SceneAction, FreezeDeleteAndClear) {
  Scene scene(scene_objects_plugins::builtinObjectTypes());
  double t = feed(scene, 0.0, 0.5, {raw("sports_ball", 0.9, 1.0, 0.0)});
  SceneActionRun run(scene, std::string(kSetupBall) + R"(,
    {"type": "SceneAction", "name": "Freeze", "operation": "freeze", "objectName": "ball"},
    {"type": "SceneAction", "name": "Unfreeze", "operation": "unfreeze", "objectName": "ball"},
    {"type": "SceneAction", "name": "Delete", "operation": "delete", "objectName": "ball"},
    {"type": "SceneAction", "name": "Delete again", "operation": "delete", "objectName": "ball"})");
  run.run(t, t + 2.0);
  for (int i = 0; i < 4; ++i) EXPECT_FALSE(run.leaf(i).leaf.hasFailed) << i << ": " << lastLog(run.leaf(i));
  EXPECT_TRUE(run.leaf(4).leaf.hasFailed);
  EXPECT_EQ(lastLog(run.leaf(4)), "no scene object 'ball'");
  EXPECT_TRUE(scene.objectNames().empty());

  SceneActionRun clear(scene,
                       std::string(kSetupBall) + R"(, {"type": "SceneAction", "name": "Clear", "operation": "clear"})");
  feed(scene, t, t + 0.3, {raw("sports_ball", 0.9, 1.0, 0.0)});
  clear.run(t + 0.3, t + 1.0);
  EXPECT_FALSE(clear.leaf(1).leaf.hasFailed);
  EXPECT_TRUE(scene.objectNames().empty());
}

TEST(SceneAction, CannotExecuteWithoutAnObjectNameOrWithBadFields) {
  Scene scene(scene_objects_plugins::builtinObjectTypes());
  SceneActionRun run(scene, R"({"type": "SceneAction", "name": "Freeze", "operation": "freeze"},
    {"type": "SceneAction", "name": "Bad", "operation": "setup", "objectName": "b", "objectFields": "{oops"})");
  run.run(0.0, 0.3);
  EXPECT_FALSE(run.leaf(0).leaf.canExecute);
  EXPECT_EQ(run.leaf(0).leaf.cannotExecuteReason, "no objectName to freeze");
  EXPECT_EQ(run.leaf(1).leaf.cannotExecuteReason, "objectFields is not a JSON object");
}

TEST(SceneAction, WithoutASceneItSaysSo) {
  EmptyScene scene;
  SceneActionRun run(scene, kSetupBall);
  run.run(0.0, 1.0);
  EXPECT_TRUE(run.leaf(0).leaf.hasFailed);
  EXPECT_EQ(lastLog(run.leaf(0)), "cannot set up 'ball' (this process runs no perception)");
}

TEST(SceneAction, FreezeAndUnfreezeTheWholeScene) {
  Scene scene(scene_objects_plugins::builtinObjectTypes());
  double t = feed(scene, 0.0, 0.5, {raw("sports_ball", 0.9, 1.0, 0.0), raw("cup", 0.9, 2.0, 1.0)});
  ASSERT_EQ(scene.setupObject("DetectedObject", "ball", R"({"detectionClass": "sports_ball"})", t), "");
  ASSERT_EQ(scene.setupObject("DetectedObject", "cup", R"({"detectionClass": "cup"})", t), "");
  SceneActionRun run(scene, R"({"type": "SceneAction", "name": "Freeze all", "operation": "freeze_scene"})");
  run.run(t, t + 0.3);
  EXPECT_FALSE(run.leaf(0).leaf.hasFailed) << lastLog(run.leaf(0));
  EXPECT_EQ(lastLog(run.leaf(0)), "freeze_scene: done");
  for (const auto& status : scene.objectStatuses(t + 10.0)) EXPECT_TRUE(status.frozen && status.ready) << status.name;
  SceneActionRun thaw(scene, R"({"type": "SceneAction", "name": "Thaw", "operation": "unfreeze_scene"})");
  thaw.run(t + 10.0, t + 10.3);
  for (const auto& status : scene.objectStatuses(t + 10.0)) EXPECT_FALSE(status.frozen) << status.name;
}

TEST(SceneAction, ConfigureTheDetectionsChangesWhatIsStable) {
  Scene scene(scene_objects_plugins::builtinObjectTypes());
  double t = feed(scene, 0.0, 0.5, {raw("sports_ball", 0.3, 1.0, 0.0)});  // confidence 0.3: stable at 0.25
  ASSERT_EQ(scene.persistentDetections(t).size(), 1u);
  EXPECT_TRUE(scene.persistentDetections(t)[0].stable);
  SceneActionRun run(scene, R"({"type": "SceneAction", "name": "Pickier", "operation": "configure_detections",
                                "settings": "{\"stable_confidence\": 0.5, \"history_window\": 3.0}"})");
  run.run(t, t + 0.3);
  EXPECT_FALSE(run.leaf(0).leaf.hasFailed) << lastLog(run.leaf(0));
  EXPECT_DOUBLE_EQ(scene.detectionParams().stable_confidence, 0.5);
  EXPECT_DOUBLE_EQ(scene.detectionParams().history_window, 3.0);
  EXPECT_FALSE(scene.persistentDetections(t)[0].stable);
  // Refused whole, nothing changed: an unknown key, a value out of range, not a number.
  for (const char* bad : {R"({"stable_confidence": 0.1, "gate": 2})",
                          R"({"stable_confidence": 0.1, "position_alpha": 0})", R"({"match_distance": "far"})"}) {
    EXPECT_FALSE(scene.configureDetections(bad).empty()) << bad;
    EXPECT_DOUBLE_EQ(scene.detectionParams().stable_confidence, 0.5) << bad;
  }
  EXPECT_EQ(scene.configureDetections(R"({"gate": 2})"),
            "detection parameters: unknown setting 'gate' (known: match_distance, history_window, position_alpha, "
            "stable_frequency, stable_confidence)");
  EXPECT_EQ(scene.configureDetections(R"({"position_alpha": 0})"),
            "detection parameters: position_alpha 0 is outside 0.01 .. 1");
}

TEST(SceneAction, ConfigureADetectorByItsName) {
  Scene scene(scene_objects_plugins::builtinObjectTypes());
  scene.declareDetector("/head_camera/hsv_detections");
  SceneActionRun run(scene, R"({"type": "SceneAction", "name": "Colors off", "operation": "configure_detector",
                                "detector": "/head_camera/hsv_detections", "settings": "{\"enabled\": false}"},
                               {"type": "SceneAction", "name": "Unknown", "operation": "configure_detector",
                                "detector": "/lidar", "settings": "{\"enabled\": false}"})");
  run.run(0.0, 0.5);
  EXPECT_FALSE(run.leaf(0).leaf.hasFailed) << lastLog(run.leaf(0));
  EXPECT_EQ(lastLog(run.leaf(0)), "configure_detector /head_camera/hsv_detections: done");
  EXPECT_FALSE(scene.detectorSettings("/head_camera/hsv_detections").enabled);
  EXPECT_TRUE(run.leaf(1).leaf.hasFailed);
  EXPECT_EQ(lastLog(run.leaf(1)), "no detector '/lidar' (known: /head_camera/hsv_detections)");
  EXPECT_EQ(scene.configureDetector("/head_camera/hsv_detections", R"({"min_confidence": 1.5})"),
            "detector '/head_camera/hsv_detections': min_confidence 1.5 is outside 0 .. 1");
  EXPECT_EQ(scene.configureDetector("/head_camera/hsv_detections", R"({"enabled": "no"})"),
            "detector '/head_camera/hsv_detections': enabled is not true or false");
  EXPECT_EQ(scene.configureDetector("/head_camera/hsv_detections", R"({"min_confidence": 0.6, "enabled": true})"), "");
  EXPECT_TRUE(scene.detectorSettings("/head_camera/hsv_detections").enabled);
  EXPECT_DOUBLE_EQ(scene.detectorSettings("/head_camera/hsv_detections").min_confidence, 0.6);
}

TEST(SceneAction, ConfigureNeedsItsDetectorAndJsonSettings) {
  Scene scene(scene_objects_plugins::builtinObjectTypes());
  SceneActionRun run(scene, R"({"type": "SceneAction", "name": "Which", "operation": "configure_detector"},
    {"type": "SceneAction", "name": "Bad", "operation": "configure_detections", "settings": "[1]"})");
  run.run(0.0, 0.3);
  EXPECT_EQ(run.leaf(0).leaf.cannotExecuteReason, "no detector to configure");
  EXPECT_EQ(run.leaf(1).leaf.cannotExecuteReason, "settings is not a JSON object");
  EmptyScene empty;
  EXPECT_EQ(empty.configureDetections("{}"), "cannot configure detections (this process runs no perception)");
}
