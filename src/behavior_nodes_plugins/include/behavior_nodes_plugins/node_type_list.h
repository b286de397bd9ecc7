#pragma once
// The node types this package exports, listed once. plugin_exports.cpp registers each with
// pluginlib, the fuzz targets register them directly (test/fuzz/fuzz_types_registry.h), and
// test_plugin_loading checks that behavior_nodes_plugins.xml declares exactly these classes.
//
// X(JsonName, Definition, Executor): the executor class is named only where X uses it, so a user
// that registers definitions alone needs none of the executor headers.

// Types whose executors need no robot: control nodes, flow leaves and Wait.
#define BEHAVIOR_NODES_PLUGINS_OFFLINE_TYPES(X)                   \
  X(Sequence, SequenceDefinition, behavior_core::ControlExecutor) \
  X(Fallback, FallbackDefinition, behavior_core::ControlExecutor) \
  X(Goto, GotoDefinition, GotoExecutor)                           \
  X(Checkpoint, CheckpointDefinition, CheckpointExecutor)         \
  X(Wait, WaitDefinition, WaitExecutor)

// Types that command the whole-body controller (action_executors.h).
#define BEHAVIOR_NODES_PLUGINS_ACTION_TYPES(X)                                          \
  X(WalkAction, WalkActionDefinition, WalkActionExecutor)                               \
  X(ArmAction, ArmActionDefinition, ArmActionExecutor)                                  \
  X(ScrewPrimitiveAction, ScrewPrimitiveActionDefinition, ScrewPrimitiveActionExecutor) \
  X(HandAction, HandActionDefinition, HandActionExecutor)                               \
  X(NeckAction, NeckActionDefinition, NeckActionExecutor)                               \
  X(SpineAction, SpineActionDefinition, SpineActionExecutor)                            \
  X(PelvisAction, PelvisActionDefinition, PelvisActionExecutor)                         \
  X(LegAction, LegActionDefinition, LegActionExecutor)

#define BEHAVIOR_NODES_PLUGINS_TYPES(X)   \
  BEHAVIOR_NODES_PLUGINS_OFFLINE_TYPES(X) \
  BEHAVIOR_NODES_PLUGINS_ACTION_TYPES(X)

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
