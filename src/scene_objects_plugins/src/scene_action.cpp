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
      .oneOf({"setup", "freeze", "unfreeze", "delete", "clear", "freeze_scene", "unfreeze_scene",
              "configure_detections", "configure_detector"})
      .describe("What to do to the behavior scene.");
  fields().declare("objectName", &objectName).optional().describe("The scene object (its frame: scene/<name>).");
  fields().declare("objectType", &objectType).optional().describe("setup: the object type, e.g. DetectedObject.");
  fields()
      .declare("objectFields", &objectFields)
      .optional()
      .describe("setup: the object's fields as JSON, e.g. {\"detectionClass\": \"sports_ball\"}.");
  fields()
      .declare("detector", &detector)
      .optional()
      .describe("configure_detector: the detector's name, its topic (e.g. /head_camera/hsv_detections).");
  fields()
      .declare("settings", &settings)
      .optional()
      .describe(
          "configure_detections: e.g. {\"stable_confidence\": 0.5}; configure_detector: {\"enabled\": false} or "
          "{\"min_confidence\": 0.6}.");
  fields()
      .declare("waitTimeout", &waitTimeout, Unit::Seconds)
      .range(0.0, 600.0)
      .optional()
      .describe("Keep retrying this long before failing (0: once).");
}

namespace {
bool isJsonObject(const std::string& text) {
  auto parsed = nlohmann::ordered_json::parse(text.empty() ? "{}" : text, nullptr, false);
  return !parsed.is_discarded() && parsed.is_object();
}
bool onOneObject(const std::string& operation) {
  return operation == "setup" || operation == "freeze" || operation == "unfreeze" || operation == "delete";
}
}  // namespace

void SceneActionExecutor::update(ExecutionContext&) {
  const auto& d = definition();
  if (onOneObject(d.operation) && d.objectName.empty()) {
    state().setCanExecute(false, "no objectName to " + d.operation);
    return;
  }
  if (d.operation == "setup" && !isJsonObject(d.objectFields)) {
    state().setCanExecute(false, "objectFields is not a JSON object");
    return;
  }
  if (d.operation == "configure_detector" && d.detector.empty()) {
    state().setCanExecute(false, "no detector to configure");
    return;
  }
  if (d.operation.rfind("configure_", 0) == 0 && !isJsonObject(d.settings)) {
    state().setCanExecute(false, "settings is not a JSON object");
    return;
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
  if (d.operation == "freeze_scene" || d.operation == "unfreeze_scene") {
    for (const auto& name : scene.objectNames()) {
      std::string error = scene.setObjectFrozen(name, d.operation == "freeze_scene", now);
      if (!error.empty()) return error;
    }
    return "";
  }
  if (d.operation == "configure_detections") return scene.configureDetections(d.settings);
  if (d.operation == "configure_detector") return scene.configureDetector(d.detector, d.settings);
  return "unknown operation '" + d.operation + "'";
}

LeafResult SceneActionExecutor::finish(ExecutionContext& context, const std::string& error) {
  const auto& d = definition();
  if (error.empty()) {
    const std::string& what = d.operation == "configure_detector" ? d.detector
                              : onOneObject(d.operation)          ? d.objectName
                                                                  : "";
    log(context, LogLevel::Info, d.operation + (what.empty() ? "" : " " + what) + ": done");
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
