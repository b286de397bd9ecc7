#pragma once
// The node types the JSON fuzz target loads, registered directly: the fuzz targets are built
// without pluginlib. Control nodes run as themselves; action nodes are parsed, validated,
// serialized and mirrored with their real definitions (every field kind, record lists included),
// and run only in dry runs, so their executor here just refuses to command a robot.

#include <behavior_core/node_type_registry.h>

#include "behavior_nodes_plugins/arm_action_definition.h"
#include "behavior_nodes_plugins/checkpoint_definition.h"
#include "behavior_nodes_plugins/control_definitions.h"
#include "behavior_nodes_plugins/goto_definition.h"
#include "behavior_nodes_plugins/hand_action_definition.h"
#include "behavior_nodes_plugins/leg_action_definition.h"
#include "behavior_nodes_plugins/neck_action_definition.h"
#include "behavior_nodes_plugins/pelvis_action_definition.h"
#include "behavior_nodes_plugins/screw_primitive_action_definition.h"
#include "behavior_nodes_plugins/spine_action_definition.h"
#include "behavior_nodes_plugins/wait_definition.h"
#include "behavior_nodes_plugins/walk_action_definition.h"
#include "checkpoint_executor.h"
#include "goto_executor.h"
#include "wait_executor.h"

class NoRobotExecutor : public behavior_core::NodeExecutor {
 public:
  using NodeExecutor::NodeExecutor;
  behavior_core::LeafResult start(behavior_core::ExecutionContext&) override { return behavior_core::LeafResult::Failed; }
};

inline const behavior_core::StaticNodeTypeRegistry& fuzzTypesRegistry() {
  namespace nodes = behavior_nodes_plugins;
  using namespace behavior_core;
  static StaticNodeTypeRegistry instance = [] {
    StaticNodeTypeRegistry r;
    r.add<nodes::SequenceDefinition, ControlExecutor>("Sequence");
    r.add<nodes::FallbackDefinition, ControlExecutor>("Fallback");
    r.add<nodes::GotoDefinition, nodes::GotoExecutor>("Goto");
    r.add<nodes::CheckpointDefinition, nodes::CheckpointExecutor>("Checkpoint");
    r.add<nodes::WaitDefinition, nodes::WaitExecutor>("Wait");
    r.add<nodes::WalkActionDefinition, NoRobotExecutor>("WalkAction");
    r.add<nodes::ArmActionDefinition, NoRobotExecutor>("ArmAction");
    r.add<nodes::ScrewPrimitiveActionDefinition, NoRobotExecutor>("ScrewPrimitiveAction");
    r.add<nodes::HandActionDefinition, NoRobotExecutor>("HandAction");
    r.add<nodes::NeckActionDefinition, NoRobotExecutor>("NeckAction");
    r.add<nodes::SpineActionDefinition, NoRobotExecutor>("SpineAction");
    r.add<nodes::PelvisActionDefinition, NoRobotExecutor>("PelvisAction");
    r.add<nodes::LegActionDefinition, NoRobotExecutor>("LegAction");
    return r;
  }();
  return instance;
}
