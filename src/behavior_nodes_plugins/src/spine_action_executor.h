#pragma once

#include "behavior_nodes_plugins/spine_action_definition.h"
#include "controller_command_executor.h"

namespace behavior_nodes_plugins {

class SpineActionExecutor : public ControllerActionExecutor<SpineActionDefinition> {
 public:
  using ControllerActionExecutor::ControllerActionExecutor;

 protected:
  std::string cannotExecuteReason(const RobotLink& link) const override;
  std::string sendCommand(RobotLink& link, const std::string& command_id, Sent& sent) override;
};

}  // namespace behavior_nodes_plugins
