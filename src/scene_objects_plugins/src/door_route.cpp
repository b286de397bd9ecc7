#include "scene_objects_plugins/door_route.h"

#include <behavior_core/behavior_scene.h>

namespace scene_objects_plugins {

using behavior_core::ExecutionContext;
using behavior_core::FieldKind;
using behavior_core::LeafResult;
using behavior_core::LogLevel;

DoorRouteDefinition::DoorRouteDefinition() {
  fields()
      .declare("doorFrame", &doorFrame)
      .optional()
      .describe("The DoorFrame scene object whose kind and hinge side choose the behavior.");
  const std::pair<const char*, std::string*> routes[] = {
      {"rightPull", &rightPull}, {"leftPull", &leftPull}, {"rightPush", &rightPush}, {"leftPush", &leftPush}};
  for (const auto& [name, target] : routes)
    fields()
        .declare(name, target)
        .as(FieldKind::NodeReference)
        .optional()
        .describe("The node to go to for this door (hinge side as the robot sees it); empty: none.");
}

void DoorRouteExecutor::update(ExecutionContext&) {
  if (definition().doorFrame.empty())
    state().setCanExecute(false, "no doorFrame to route on");
  else
    state().setCanExecute(true);
}

LeafResult DoorRouteExecutor::start(ExecutionContext& context) {
  const auto& d = definition();
  std::string reason, kind, side, open;
  if (!robot().scene.objectReady(d.doorFrame, context.now(), reason) ||
      !(reason = robot().scene.objectProperty(d.doorFrame, "kind", kind)).empty() ||
      !(reason = robot().scene.objectProperty(d.doorFrame, "hinge_side", side)).empty()) {
    log(context, LogLevel::Error, "cannot route: " + reason);
    return LeafResult::Failed;
  }
  robot().scene.objectProperty(d.doorFrame, "open_deg", open);
  const bool right = side == "right", push = kind == "push";
  const std::string& target = push ? (right ? d.rightPush : d.leftPush) : (right ? d.rightPull : d.leftPull);
  const std::string door = side + "-hinged " + kind + " door" + (open.empty() ? "" : " (open " + open + " deg)");
  if (target.empty()) {
    log(context, LogLevel::Error,
        "no behavior for a " + door + ": " + (right ? "right" : "left") + (push ? "Push" : "Pull") + " is empty");
    return LeafResult::Failed;
  }
  std::string error;
  if (!context.requestGoto(target, error)) {
    log(context, LogLevel::Error, "cannot route the " + door + ": " + error);
    return LeafResult::Failed;
  }
  log(context, LogLevel::Info, door + ": going to '" + target + "'");
  return LeafResult::Succeeded;
}

}  // namespace scene_objects_plugins
