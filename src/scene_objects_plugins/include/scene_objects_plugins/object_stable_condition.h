#pragma once
// ObjectStableCondition: a leaf that succeeds when a privileged scene object exists and has been
// ready (it has a frame that is fresh: a live object's perception within its timeout, or frozen)
// for at least minStableSeconds without a break, as the scene's objectReady says. It fails at once
// with the scene's reason otherwise, so a sequence halts before acting on an object the robot
// lost, and a fallback can go and search for it (paper: the tree abandons a stale pick).

#include <behavior_core/node_definition.h>
#include <behavior_core/node_executor.h>
#include <behavior_core/node_type.h>

namespace scene_objects_plugins {

class ObjectStableConditionDefinition : public behavior_core::ConditionDefinition {
 public:
  ObjectStableConditionDefinition();
  std::string objectName;
  double minStableSeconds = 0.0;
};

class ObjectStableConditionExecutor : public behavior_core::ConditionExecutor<ObjectStableConditionDefinition> {
 public:
  using ConditionExecutor::ConditionExecutor;
  // Every tick, running or not: when the object's unbroken readiness began.
  void update(behavior_core::ExecutionContext& context) override;
  bool evaluate(behavior_core::ExecutionContext& context) override;

 private:
  bool ready_ = false;
  double ready_since_ = 0.0;
  std::string reason_;  // why it is not ready, from the last update
};

using ObjectStableConditionType =
    behavior_core::NodeTypeOf<ObjectStableConditionDefinition, ObjectStableConditionExecutor>;

}  // namespace scene_objects_plugins
