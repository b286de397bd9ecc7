#include "scene_objects_plugins/object_stable_condition.h"

#include <cstdio>

#include <behavior_core/behavior_scene.h>

namespace scene_objects_plugins {

using behavior_core::ExecutionContext;
using behavior_core::LogLevel;
using behavior_core::Unit;

ObjectStableConditionDefinition::ObjectStableConditionDefinition() {
  fields()
      .declare("objectName", &objectName)
      .describe("The privileged scene object that must exist and be fresh (scene/<name>).");
  fields()
      .declare("minStableSeconds", &minStableSeconds, Unit::Seconds)
      .range(0.0, 600.0)
      .optional()
      .describe("How long it must have been ready without a break (0: ready now).");
}

void ObjectStableConditionExecutor::update(ExecutionContext& context) {
  const auto& d = definition();
  if (d.objectName.empty()) {
    ready_ = false;
    state().setCanExecute(false, "no objectName to check");
    return;
  }
  std::string reason;
  const bool ready = robot().scene.objectReady(d.objectName, context.now(), reason);
  if (ready && !ready_) ready_since_ = context.now();
  ready_ = ready;
  reason_ = ready ? std::string() : reason;
  state().setCanExecute(true);
}

bool ObjectStableConditionExecutor::evaluate(ExecutionContext& context) {
  update(context);  // the scene as it is now, not as of the last tick
  const auto& d = definition();
  if (!ready_) {
    log(context, LogLevel::Warn, reason_);
    return false;
  }
  const double stable_for = context.now() - ready_since_;
  char text[160];
  if (stable_for + 1e-9 < d.minStableSeconds) {
    std::snprintf(text, sizeof(text), "'%s' ready for %.1f s only (wanted %.1f s)", d.objectName.c_str(), stable_for,
                  d.minStableSeconds);
    log(context, LogLevel::Warn, text);
    return false;
  }
  std::snprintf(text, sizeof(text), "'%s' ready for %.1f s", d.objectName.c_str(), stable_for);
  log(context, LogLevel::Info, text);
  return true;
}

}  // namespace scene_objects_plugins
