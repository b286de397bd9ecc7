#pragma once
// The control node types, registered directly: the fuzz targets are built without pluginlib.

#include <behavior_core/node_type_registry.h>

#include "behavior_nodes_plugins/checkpoint_definition.h"
#include "behavior_nodes_plugins/control_definitions.h"
#include "behavior_nodes_plugins/goto_definition.h"
#include "behavior_nodes_plugins/wait_definition.h"
#include "checkpoint_executor.h"
#include "goto_executor.h"
#include "wait_executor.h"

inline const behavior_core::StaticNodeTypeRegistry& controlTypesRegistry() {
  namespace nodes = behavior_nodes_plugins;
  using namespace behavior_core;
  static StaticNodeTypeRegistry instance = [] {
    StaticNodeTypeRegistry r;
    r.add<nodes::SequenceDefinition, ControlExecutor>("Sequence");
    r.add<nodes::FallbackDefinition, ControlExecutor>("Fallback");
    r.add<nodes::GotoDefinition, nodes::GotoExecutor>("Goto");
    r.add<nodes::CheckpointDefinition, nodes::CheckpointExecutor>("Checkpoint");
    r.add<nodes::WaitDefinition, nodes::WaitExecutor>("Wait");
    return r;
  }();
  return instance;
}
