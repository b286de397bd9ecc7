#pragma once
// SceneAction: the leaf that manages the behavior scene from the tree (paper, "Behavior scene"):
// set up an object of a type with its fields, freeze or unfreeze it, delete it; clear, freeze or
// unfreeze the whole scene; configure the persistent detections or a detector. It acts on the scene its executor was
// given (robot().scene) and finishes at once, or, with waitTimeout, retries until the scene can do it (a detection
// becoming stable) and then fails with the scene's reason ("no stable sports_ball detection").

#include <behavior_core/node_definition.h>
#include <behavior_core/node_executor.h>
#include <behavior_core/node_type.h>

namespace scene_objects_plugins {

class SceneActionDefinition : public behavior_core::ActionDefinition {
 public:
  SceneActionDefinition();
  // setup | freeze | unfreeze | delete | clear | freeze_scene | unfreeze_scene | configure_detections |
  // configure_detector
  std::string operation = "setup";
  std::string objectName;
  std::string objectType = "DetectedObject";
  std::string objectFields = "{}";  // setup: the object's fields as a JSON object
  std::string detector;             // configure_detector: its name (topic)
  std::string settings = "{}";      // configure_*: the settings as a JSON object
  double waitTimeout = 0.0;         // s to keep retrying; 0: try once
};

class SceneActionExecutor : public behavior_core::TypedExecutor<SceneActionDefinition> {
 public:
  using TypedExecutor::TypedExecutor;
  void update(behavior_core::ExecutionContext& context) override;
  behavior_core::LeafResult start(behavior_core::ExecutionContext& context) override;
  behavior_core::LeafResult poll(behavior_core::ExecutionContext& context) override;

 private:
  // "" when the scene did it, else its reason.
  std::string attempt(double now);
  behavior_core::LeafResult finish(behavior_core::ExecutionContext& context, const std::string& error);
  double deadline_ = 0.0;
};

using SceneActionType = behavior_core::NodeTypeOf<SceneActionDefinition, SceneActionExecutor>;

}  // namespace scene_objects_plugins
