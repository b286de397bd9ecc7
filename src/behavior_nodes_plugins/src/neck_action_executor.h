#pragma once

#include "behavior_nodes_plugins/neck_action_definition.h"
#include "controller_command_executor.h"

namespace behavior_nodes_plugins {

class NeckActionExecutor : public ControllerActionExecutor<NeckActionDefinition> {
 public:
  using ControllerActionExecutor::ControllerActionExecutor;

 protected:
  std::string cannotExecuteReason(const RobotLink& link) const override;
  std::string sendCommand(RobotLink& link, const std::string& command_id, Sent& sent) override;
};

}  // namespace behavior_nodes_plugins
