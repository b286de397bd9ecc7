#include "scene_objects_plugins/scene_action.h"

#include <nlohmann/json.hpp>

#include <behavior_core/behavior_scene.h>

namespace scene_objects_plugins {

using behavior_core::ExecutionContext;
using behavior_core::LeafResult;
using behavior_core::LogLevel;
using behavior_core::Unit;

SceneActionDefinition::SceneActionDefinition() {
  fields()
      .declare("operation", &operation)
      .oneOf({"setup", "freeze", "unfreeze", "delete", "clear"})
      .describe("What to do to the behavior scene.");
  fields().declare("objectName", &objectName).optional().describe("The scene object (its frame: scene/<name>).");
  fields().declare("objectType", &objectType).optional().describe("setup: the object type, e.g. DetectedObject.");
  fields()
      .declare("objectFields", &objectFields)
      .optional()
      .describe("setup: the object's fields as JSON, e.g. {\"detectionClass\": \"sports_ball\"}.");
  fields()
      .declare("waitTimeout", &waitTimeout, Unit::Seconds)
      .range(0.0, 600.0)
      .optional()
      .describe("Keep retrying this long before failing (0: once).");
}

void SceneActionExecutor::update(ExecutionContext&) {
  const auto& d = definition();
  if (d.operation != "clear" && d.objectName.empty()) {
    state().setCanExecute(false, "no objectName to " + d.operation);
    return;
  }
  if (d.operation == "setup") {
    auto fields = nlohmann::ordered_json::parse(d.objectFields.empty() ? "{}" : d.objectFields, nullptr, false);
    if (fields.is_discarded() || !fields.is_object()) {
      state().setCanExecute(false, "objectFields is not a JSON object");
      return;
    }
  }
  state().setCanExecute(true);
}

std::string SceneActionExecutor::attempt(double now) {
  const auto& d = definition();
  auto& scene = robot().scene;
  if (d.operation == "setup") return scene.setupObject(d.objectType, d.objectName, d.objectFields, now);
  if (d.operation == "freeze" || d.operation == "unfreeze") {
    return scene.setObjectFrozen(d.objectName, d.operation == "freeze", now);
  }
  if (d.operation == "delete") return scene.deleteObject(d.objectName);
  if (d.operation == "clear") return scene.clearObjects();
  return "unknown operation '" + d.operation + "'";
}

LeafResult SceneActionExecutor::finish(ExecutionContext& context, const std::string& error) {
  const auto& d = definition();
  if (error.empty()) {
    log(context, LogLevel::Info, d.operation + (d.objectName.empty() ? "" : " " + d.objectName) + ": done");
    return LeafResult::Succeeded;
  }
  log(context, LogLevel::Error, error);
  return LeafResult::Failed;
}

LeafResult SceneActionExecutor::start(ExecutionContext& context) {
  deadline_ = context.now() + definition().waitTimeout;
  std::string error = attempt(context.now());
  if (!error.empty() && definition().waitTimeout > 0.0) return LeafResult::Running;
  return finish(context, error);
}

LeafResult SceneActionExecutor::poll(ExecutionContext& context) {
  std::string error = attempt(context.now());
  if (!error.empty() && context.now() < deadline_) return LeafResult::Running;
  return finish(context, error);
}

}  // namespace scene_objects_plugins
