// SceneAction through the real tree executor, with a scene injected in its RobotContext as the
// executor node does: setup (once, or retried until a detection is stable), freeze, unfreeze,
// delete, clear; failures carry the scene's reason; a process without a scene says so.
#include <filesystem>

#include <gtest/gtest.h>

#include <behavior_core/behavior_files.h>
#include <behavior_core/behavior_tree.h>
#include <behavior_core/node_type_registry.h>
#include <behavior_core/offline_robot.h>
#include <behavior_core/tree_executor.h>

#include "scene_objects_plugins/scene_action.h"
#include "scene_test_support.h"

using namespace behavior_core;
using scene_objects_plugins::Scene;
using scene_test::feed;
using scene_test::raw;

namespace {

class Root : public ControlDefinition {};

const StaticNodeTypeRegistry& types() {
  static StaticNodeTypeRegistry registry = [] {
    StaticNodeTypeRegistry r;
    r.add<Root, ControlExecutor>("Sequence");
    r.add<scene_objects_plugins::SceneActionDefinition, scene_objects_plugins::SceneActionExecutor>("SceneAction");
    return r;
  }();
  return registry;
}

// The leaf's last message of its own (the tree executor adds "failed" after it).
std::string lastLog(const NodeState& leaf) {
  std::string text;
  for (const auto& entry : leaf.log.entries()) {
    if (entry.text != "failed" && entry.text.rfind("started", 0) != 0) text = entry.text;
  }
  return text;
}

// A tree of scene actions run to its end (or its first failure) against a scene.
class SceneActionRun {
 public:
  SceneActionRun(BehaviorScene& scene, const std::string& leaves_json) : context_{link_, scene, table_, log_} {
    BehaviorFiles files(std::filesystem::temp_directory_path(), types());
    auto loaded = files.parse(R"({"type": "Sequence", "name": "Root", "children": [)" + leaves_json + "]}", "inline");
    EXPECT_TRUE(loaded.ok()) << formatProblems(loaded.problems);
    tree_ = std::make_unique<BehaviorTree>(loaded.root, makeExecutorFactory(types(), context_));
    executor_ = std::make_unique<TreeExecutor>(*tree_);
    tree_->controls().automaticExecution = true;
  }
  // Ticks at 10 Hz from `from` while automatic execution is on, at most until `to`; calls between(t) each tick.
  double run(double from, double to, const std::function<void(double)>& between = {}) {
    double t = from;
    for (; t <= to && tree_->controls().automaticExecution; t += 0.1) {
      if (between) between(t);
      executor_->tick(t);
    }
    return t;
  }
  const NodeState& leaf(int index) const { return *tree_->leaves()[index]; }

 private:
  OfflineRobotLink link_;
  MirrorTable table_;
  DiscardingLogSink log_;
  RobotContext context_;
  std::unique_ptr<BehaviorTree> tree_;
  std::unique_ptr<TreeExecutor> executor_;
};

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
