#pragma once

#include "behavior_nodes_plugins/screw_primitive_action_definition.h"
#include "controller_command_executor.h"

namespace behavior_nodes_plugins {

// Sends the helix as a palm waypoint trajectory in the world frame.
class ScrewPrimitiveActionExecutor : public ControllerActionExecutor<ScrewPrimitiveActionDefinition> {
 public:
  using ControllerActionExecutor::ControllerActionExecutor;

 protected:
  std::string cannotExecuteReason(const RobotLink& link) const override;
  std::string sendCommand(RobotLink& link, const std::string& command_id, Sent& sent) override;
};

}  // namespace behavior_nodes_plugins
