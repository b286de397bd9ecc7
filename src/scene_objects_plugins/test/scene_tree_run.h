#pragma once
// A tree of the scene's leaves (SceneAction, the conditions, DoorRoute) under a Sequence, run
// through the real tree executor with a scene injected in its RobotContext as the executor node does.
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include <behavior_core/behavior_files.h>
#include <behavior_core/behavior_tree.h>
#include <behavior_core/node_type_registry.h>
#include <behavior_core/offline_robot.h>
#include <behavior_core/tree_executor.h>

#include "scene_objects_plugins/door_route.h"
#include "scene_objects_plugins/object_stable_condition.h"
#include "scene_objects_plugins/region_clear_condition.h"
#include "scene_objects_plugins/scene_action.h"
#include "scene_objects_plugins/shape_contains_condition.h"

namespace scene_test {

class Root : public behavior_core::ControlDefinition {};

inline const behavior_core::StaticNodeTypeRegistry& sceneLeafTypes() {
  static behavior_core::StaticNodeTypeRegistry registry = [] {
    behavior_core::StaticNodeTypeRegistry r;
    r.add<Root, behavior_core::ControlExecutor>("Sequence");
    r.add<scene_objects_plugins::SceneActionDefinition, scene_objects_plugins::SceneActionExecutor>("SceneAction");
    r.add<scene_objects_plugins::ShapeContainsConditionDefinition,
          scene_objects_plugins::ShapeContainsConditionExecutor>("ShapeContainsCondition");
    r.add<scene_objects_plugins::ObjectStableConditionDefinition, scene_objects_plugins::ObjectStableConditionExecutor>(
        "ObjectStableCondition");
    r.add<scene_objects_plugins::RegionClearConditionDefinition, scene_objects_plugins::RegionClearConditionExecutor>(
        "RegionClearCondition");
    r.add<scene_objects_plugins::DoorRouteDefinition, scene_objects_plugins::DoorRouteExecutor>("DoorRoute");
    return r;
  }();
  return registry;
}

// The leaf's last message of its own (the tree executor adds "failed" after it).
inline std::string lastLog(const behavior_core::NodeState& leaf) {
  std::string text;
  for (const auto& entry : leaf.log.entries()) {
    if (entry.text != "failed" && entry.text.rfind("started", 0) != 0) text = entry.text;
  }
  return text;
}

class SceneTreeRun {
 public:
  SceneTreeRun(behavior_core::BehaviorScene& scene, const std::string& leaves_json)
      : context_{link_, scene, table_, log_} {
    behavior_core::BehaviorFiles files(std::filesystem::temp_directory_path(), sceneLeafTypes());
    auto loaded = files.parse(R"({"type": "Sequence", "name": "Root", "children": [)" + leaves_json + "]}", "inline");
    EXPECT_TRUE(loaded.ok()) << behavior_core::formatProblems(loaded.problems);
    tree_ = std::make_unique<behavior_core::BehaviorTree>(
        loaded.root, behavior_core::makeExecutorFactory(sceneLeafTypes(), context_));
    executor_ = std::make_unique<behavior_core::TreeExecutor>(*tree_);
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
  const behavior_core::NodeState& leaf(int index) const { return *tree_->leaves()[index]; }
  // One tick at t; with automatic execution off the leaves only update (what they can execute).
  void tick(double t) { executor_->tick(t); }
  void setAutomatic(bool on) { tree_->controls().automaticExecution = on; }

 private:
  behavior_core::OfflineRobotLink link_;
  behavior_core::MirrorTable table_;
  behavior_core::DiscardingLogSink log_;
  behavior_core::RobotContext context_;
  std::unique_ptr<behavior_core::BehaviorTree> tree_;
  std::unique_ptr<behavior_core::TreeExecutor> executor_;
};

}  // namespace scene_test
