#pragma once
// The executors of the action types. Each runs through ControllerCommandExecutor; what differs per
// type is three functions of its definition, overloaded here and defined in
// <type>_action_executor.cpp:
//   actionBlocker(definition, robot)   what a command sent now would lack (empty: it could be sent)
//   sendAction(definition, robot, id, now, sent)   resolves frames, builds and sends the command
//   actionTopic(definition)            where it goes (body-part commands unless overloaded)
// A new action type adds its two declarations below and one alias.

#include <string>

#include <behavior_core/robot_context.h>

#include "behavior_nodes_plugins/arm_action_definition.h"
#include "behavior_nodes_plugins/hand_action_definition.h"
#include "behavior_nodes_plugins/leg_action_definition.h"
#include "behavior_nodes_plugins/neck_action_definition.h"
#include "behavior_nodes_plugins/pelvis_action_definition.h"
#include "behavior_nodes_plugins/screw_primitive_action_definition.h"
#include "behavior_nodes_plugins/spine_action_definition.h"
#include "behavior_nodes_plugins/walk_action_definition.h"
#include "controller_command_executor.h"

namespace behavior_nodes_plugins {

using behavior_core::RobotContext;

std::string actionBlocker(const WalkActionDefinition& walk, const RobotContext& robot);
std::string sendAction(const WalkActionDefinition& walk, RobotContext& robot, const std::string& id, double now,
                       CommandSent& sent);
std::string actionBlocker(const ArmActionDefinition& arm, const RobotContext& robot);
std::string sendAction(const ArmActionDefinition& arm, RobotContext& robot, const std::string& id, double now,
                       CommandSent& sent);
std::string actionBlocker(const ScrewPrimitiveActionDefinition& screw, const RobotContext& robot);
std::string sendAction(const ScrewPrimitiveActionDefinition& screw, RobotContext& robot, const std::string& id,
                       double now, CommandSent& sent);
std::string actionBlocker(const HandActionDefinition& hand, const RobotContext& robot);
std::string sendAction(const HandActionDefinition& hand, RobotContext& robot, const std::string& id, double now,
                       CommandSent& sent);
std::string actionBlocker(const NeckActionDefinition& neck, const RobotContext& robot);
std::string sendAction(const NeckActionDefinition& neck, RobotContext& robot, const std::string& id, double now,
                       CommandSent& sent);
std::string actionBlocker(const SpineActionDefinition& spine, const RobotContext& robot);
std::string sendAction(const SpineActionDefinition& spine, RobotContext& robot, const std::string& id, double now,
                       CommandSent& sent);
std::string actionBlocker(const PelvisActionDefinition& pelvis, const RobotContext& robot);
std::string sendAction(const PelvisActionDefinition& pelvis, RobotContext& robot, const std::string& id, double now,
                       CommandSent& sent);
std::string actionBlocker(const LegActionDefinition& leg, const RobotContext& robot);
std::string sendAction(const LegActionDefinition& leg, RobotContext& robot, const std::string& id, double now,
                       CommandSent& sent);

inline behavior_core::CommandTopic actionTopic(const behavior_core::NodeDefinition&) {
  return behavior_core::CommandTopic::BodyPartCommand;
}
inline behavior_core::CommandTopic actionTopic(const WalkActionDefinition&) {
  return behavior_core::CommandTopic::Footsteps;
}

template <class DefinitionT>
class ActionExecutor final : public ControllerCommandExecutor {
 public:
  using ControllerCommandExecutor::ControllerCommandExecutor;

 private:
  const DefinitionT& definition() const { return static_cast<const DefinitionT&>(state().definition()); }
  std::string cannotExecuteReason() const override { return actionBlocker(definition(), robot()); }
  behavior_core::CommandTopic topic() const override { return actionTopic(definition()); }
  std::string sendCommand(const std::string& id, double now, CommandSent& sent) override {
    return sendAction(definition(), robot(), id, now, sent);
  }
};

using WalkActionExecutor = ActionExecutor<WalkActionDefinition>;
using ArmActionExecutor = ActionExecutor<ArmActionDefinition>;
using ScrewPrimitiveActionExecutor = ActionExecutor<ScrewPrimitiveActionDefinition>;
using HandActionExecutor = ActionExecutor<HandActionDefinition>;
using NeckActionExecutor = ActionExecutor<NeckActionDefinition>;
using SpineActionExecutor = ActionExecutor<SpineActionDefinition>;
using PelvisActionExecutor = ActionExecutor<PelvisActionDefinition>;
using LegActionExecutor = ActionExecutor<LegActionDefinition>;

}  // namespace behavior_nodes_plugins
