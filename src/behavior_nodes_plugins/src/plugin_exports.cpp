// Every node type this package exports to pluginlib. Lookup names are in behavior_nodes_plugins.xml.
#include <pluginlib/class_list_macros.hpp>

#include <behavior_core/node_type.h>

#include "behavior_nodes_plugins/checkpoint_definition.h"
#include "behavior_nodes_plugins/control_definitions.h"
#include "behavior_nodes_plugins/goto_definition.h"
#include "behavior_nodes_plugins/wait_definition.h"
#include "checkpoint_executor.h"
#include "goto_executor.h"
#include "wait_executor.h"

namespace behavior_nodes_plugins {
using SequenceType = behavior_core::NodeTypeOf<SequenceDefinition, behavior_core::ControlExecutor>;
using FallbackType = behavior_core::NodeTypeOf<FallbackDefinition, behavior_core::ControlExecutor>;
using GotoType = behavior_core::NodeTypeOf<GotoDefinition, GotoExecutor>;
using CheckpointType = behavior_core::NodeTypeOf<CheckpointDefinition, CheckpointExecutor>;
using WaitType = behavior_core::NodeTypeOf<WaitDefinition, WaitExecutor>;
}  // namespace behavior_nodes_plugins

PLUGINLIB_EXPORT_CLASS(behavior_nodes_plugins::SequenceType, behavior_core::NodeType)
PLUGINLIB_EXPORT_CLASS(behavior_nodes_plugins::FallbackType, behavior_core::NodeType)
PLUGINLIB_EXPORT_CLASS(behavior_nodes_plugins::GotoType, behavior_core::NodeType)
PLUGINLIB_EXPORT_CLASS(behavior_nodes_plugins::CheckpointType, behavior_core::NodeType)
PLUGINLIB_EXPORT_CLASS(behavior_nodes_plugins::WaitType, behavior_core::NodeType)
