#pragma once

#include "behavior_nodes_plugins/arm_action_definition.h"
#include "controller_command_executor.h"

namespace behavior_nodes_plugins {

class ArmActionExecutor : public ControllerActionExecutor<ArmActionDefinition> {
 public:
  using ControllerActionExecutor::ControllerActionExecutor;

 protected:
  std::string cannotExecuteReason(const RobotLink& link) const override;
  std::string sendCommand(RobotLink& link, const std::string& command_id, Sent& sent) override;

 private:
  std::string jointGoal(const RobotLink& link, std::vector<double>& degrees) const;
};

}  // namespace behavior_nodes_plugins
