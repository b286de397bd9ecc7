// ObjectStableCondition through the real tree executor and the real scene fed detections at 10 Hz:
// it fails with the scene's reason for a missing or stale object, succeeds for a fresh (or frozen)
// one with how long it has been ready, and counts readiness without a break for minStableSeconds.
#include <gtest/gtest.h>

#include "scene_objects_plugins/scene.h"
#include "scene_test_support.h"
#include "scene_tree_run.h"

using scene_objects_plugins::Scene;
using scene_test::feed;
using scene_test::lastLog;
using scene_test::raw;
using scene_test::SceneTreeRun;

namespace {

const char* kBallFields = R"({"detectionClass": "sports_ball"})";

std::string stable(double min_seconds) {
  return R"({"type": "ObjectStableCondition", "name": "Ball stable", "objectName": "ball", "minStableSeconds": )" +
         std::to_string(min_seconds) + "}";
}

// A scene holding a live DetectedObject 'ball', fed until `until`.
double sceneWithBall(Scene& scene, double until) {
  feed(scene, 0.0, 0.5, {raw("sports_ball", 0.9, 1.0, 0.0)});
  EXPECT_EQ(scene.setupObject("DetectedObject", "ball", kBallFields, 0.6), "");
  return feed(scene, 0.6, until, {raw("sports_ball", 0.9, 1.0, 0.0)});
}

}  // namespace

TEST(ObjectStableCondition, AMissingObjectFailsWithTheScenesReason) {
  Scene scene(scene_objects_plugins::builtinObjectTypes());
  SceneTreeRun run(scene, stable(0.0));
  run.run(0.0, 0.5);
  EXPECT_TRUE(run.leaf(0).leaf.hasFailed);
  EXPECT_EQ(lastLog(run.leaf(0)), "no scene object 'ball'");
}

TEST(ObjectStableCondition, AFreshObjectSucceedsAndSaysForHowLong) {
  Scene scene(scene_objects_plugins::builtinObjectTypes());
  const double t = sceneWithBall(scene, 1.0);
  SceneTreeRun run(scene, stable(0.0));
  run.run(t, t + 0.5);
  EXPECT_FALSE(run.leaf(0).leaf.hasFailed) << lastLog(run.leaf(0));
  EXPECT_EQ(lastLog(run.leaf(0)), "'ball' ready for 0.0 s");
}

TEST(ObjectStableCondition, ReadinessMustLastMinStableSecondsWithoutABreak) {
  Scene scene(scene_objects_plugins::builtinObjectTypes());
  double t = sceneWithBall(scene, 1.0);
  // Checked at once: ready, but not for long enough.
  SceneTreeRun early(scene, stable(1.0));
  early.run(t, t + 0.5);
  EXPECT_TRUE(early.leaf(0).leaf.hasFailed);
  EXPECT_EQ(lastLog(early.leaf(0)), "'ball' ready for 0.0 s only (wanted 1.0 s)");

  // Watched while the camera keeps seeing the ball, then checked.
  SceneTreeRun watched(scene, stable(1.0));
  watched.setAutomatic(false);
  for (; t < 2.6; t += 0.1) {
    scene.addDetections(t, {raw("sports_ball", 0.9, 1.0, 0.0)}, scene_test::cameraLookingAlongX(), t + 0.08);
    watched.tick(t);
  }
  watched.setAutomatic(true);
  watched.run(t, t + 0.5);
  EXPECT_FALSE(watched.leaf(0).leaf.hasFailed) << lastLog(watched.leaf(0));
  EXPECT_NE(lastLog(watched.leaf(0)).find("'ball' ready for 1.6 s"), std::string::npos) << lastLog(watched.leaf(0));
}

TEST(ObjectStableCondition, ALostObjectGoesStaleAndFailsAndAFrozenOneNeverDoes) {
  Scene scene(scene_objects_plugins::builtinObjectTypes());
  const double last_seen = sceneWithBall(scene, 1.0);
  SceneTreeRun run(scene, stable(0.0));
  run.run(last_seen + 5.0, last_seen + 5.5);  // nothing seen for 5 s
  EXPECT_TRUE(run.leaf(0).leaf.hasFailed);
  EXPECT_NE(lastLog(run.leaf(0)).find("scene object 'ball' is stale for"), std::string::npos) << lastLog(run.leaf(0));

  Scene frozen_scene(scene_objects_plugins::builtinObjectTypes());
  const double frozen_at = sceneWithBall(frozen_scene, 1.0);
  ASSERT_EQ(frozen_scene.setObjectFrozen("ball", true, frozen_at), "");
  SceneTreeRun frozen(frozen_scene, stable(0.0));
  frozen.run(frozen_at + 5.0, frozen_at + 5.5);
  EXPECT_FALSE(frozen.leaf(0).leaf.hasFailed) << lastLog(frozen.leaf(0));
}

TEST(ObjectStableCondition, WithAnEmptyObjectNameItCannotExecute) {
  Scene scene(scene_objects_plugins::builtinObjectTypes());
  SceneTreeRun run(scene, R"({"type": "ObjectStableCondition", "name": "Which?", "objectName": ""})");
  run.setAutomatic(false);
  run.tick(0.0);
  EXPECT_FALSE(run.leaf(0).leaf.canExecute);
  EXPECT_EQ(run.leaf(0).leaf.cannotExecuteReason, "no objectName to check");
}
