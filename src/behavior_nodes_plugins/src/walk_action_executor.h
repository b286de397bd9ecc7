#pragma once

#include "behavior_nodes_plugins/walk_action_definition.h"
#include "controller_command_executor.h"

namespace behavior_nodes_plugins {

// Sends the walk as one footstep plan in the world frame (/wbc/footsteps).
class WalkActionExecutor : public ControllerActionExecutor<WalkActionDefinition> {
 public:
  using ControllerActionExecutor::ControllerActionExecutor;

 protected:
  CommandTopic topic() const override { return CommandTopic::Footsteps; }
  std::string cannotExecuteReason(const RobotLink& link) const override;
  std::string sendCommand(RobotLink& link, const std::string& command_id, Sent& sent) override;
};

}  // namespace behavior_nodes_plugins
