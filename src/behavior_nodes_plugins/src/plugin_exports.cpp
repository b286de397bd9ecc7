// Every node type this package exports to pluginlib. Lookup names are in behavior_nodes_plugins.xml.
#include <pluginlib/class_list_macros.hpp>

#include <behavior_core/node_type.h>

#include "behavior_nodes_plugins/arm_action_definition.h"
#include "behavior_nodes_plugins/checkpoint_definition.h"
#include "behavior_nodes_plugins/control_definitions.h"
#include "behavior_nodes_plugins/goto_definition.h"
#include "behavior_nodes_plugins/wait_definition.h"
#include "behavior_nodes_plugins/walk_action_definition.h"
#include "behavior_nodes_plugins/screw_primitive_action_definition.h"
#include "behavior_nodes_plugins/hand_action_definition.h"
#include "behavior_nodes_plugins/neck_action_definition.h"
#include "behavior_nodes_plugins/spine_action_definition.h"
#include "behavior_nodes_plugins/pelvis_action_definition.h"
#include "behavior_nodes_plugins/leg_action_definition.h"
#include "walk_action_executor.h"
#include "arm_action_executor.h"
#include "screw_primitive_action_executor.h"
#include "hand_action_executor.h"
#include "neck_action_executor.h"
#include "spine_action_executor.h"
#include "pelvis_action_executor.h"
#include "leg_action_executor.h"
#include "checkpoint_executor.h"
#include "goto_executor.h"
#include "wait_executor.h"

namespace behavior_nodes_plugins {
using SequenceType = behavior_core::NodeTypeOf<SequenceDefinition, behavior_core::ControlExecutor>;
using FallbackType = behavior_core::NodeTypeOf<FallbackDefinition, behavior_core::ControlExecutor>;
using GotoType = behavior_core::NodeTypeOf<GotoDefinition, GotoExecutor>;
using CheckpointType = behavior_core::NodeTypeOf<CheckpointDefinition, CheckpointExecutor>;
using WaitType = behavior_core::NodeTypeOf<WaitDefinition, WaitExecutor>;
using WalkActionType = behavior_core::NodeTypeOf<WalkActionDefinition, WalkActionExecutor>;
using ArmActionType = behavior_core::NodeTypeOf<ArmActionDefinition, ArmActionExecutor>;
using ScrewPrimitiveActionType = behavior_core::NodeTypeOf<ScrewPrimitiveActionDefinition, ScrewPrimitiveActionExecutor>;
using HandActionType = behavior_core::NodeTypeOf<HandActionDefinition, HandActionExecutor>;
using NeckActionType = behavior_core::NodeTypeOf<NeckActionDefinition, NeckActionExecutor>;
using SpineActionType = behavior_core::NodeTypeOf<SpineActionDefinition, SpineActionExecutor>;
using PelvisActionType = behavior_core::NodeTypeOf<PelvisActionDefinition, PelvisActionExecutor>;
using LegActionType = behavior_core::NodeTypeOf<LegActionDefinition, LegActionExecutor>;
}  // namespace behavior_nodes_plugins

PLUGINLIB_EXPORT_CLASS(behavior_nodes_plugins::SequenceType, behavior_core::NodeType)
PLUGINLIB_EXPORT_CLASS(behavior_nodes_plugins::FallbackType, behavior_core::NodeType)
PLUGINLIB_EXPORT_CLASS(behavior_nodes_plugins::GotoType, behavior_core::NodeType)
PLUGINLIB_EXPORT_CLASS(behavior_nodes_plugins::CheckpointType, behavior_core::NodeType)
PLUGINLIB_EXPORT_CLASS(behavior_nodes_plugins::WaitType, behavior_core::NodeType)
PLUGINLIB_EXPORT_CLASS(behavior_nodes_plugins::WalkActionType, behavior_core::NodeType)
PLUGINLIB_EXPORT_CLASS(behavior_nodes_plugins::ArmActionType, behavior_core::NodeType)
PLUGINLIB_EXPORT_CLASS(behavior_nodes_plugins::ScrewPrimitiveActionType, behavior_core::NodeType)
PLUGINLIB_EXPORT_CLASS(behavior_nodes_plugins::HandActionType, behavior_core::NodeType)
PLUGINLIB_EXPORT_CLASS(behavior_nodes_plugins::NeckActionType, behavior_core::NodeType)
PLUGINLIB_EXPORT_CLASS(behavior_nodes_plugins::SpineActionType, behavior_core::NodeType)
PLUGINLIB_EXPORT_CLASS(behavior_nodes_plugins::PelvisActionType, behavior_core::NodeType)
PLUGINLIB_EXPORT_CLASS(behavior_nodes_plugins::LegActionType, behavior_core::NodeType)
