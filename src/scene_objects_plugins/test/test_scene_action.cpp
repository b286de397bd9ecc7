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
