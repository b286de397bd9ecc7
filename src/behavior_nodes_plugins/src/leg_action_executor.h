#pragma once

#include "behavior_nodes_plugins/leg_action_definition.h"
#include "controller_command_executor.h"

namespace behavior_nodes_plugins {

class LegActionExecutor : public ControllerActionExecutor<LegActionDefinition> {
 public:
  using ControllerActionExecutor::ControllerActionExecutor;

 protected:
  std::string cannotExecuteReason(const RobotLink& link) const override;
  std::string sendCommand(RobotLink& link, const std::string& command_id, Sent& sent) override;
};

}  // namespace behavior_nodes_plugins
