// Every node type this package exports to pluginlib, from the one list (node_type_list.h). Lookup
// names and descriptions are in behavior_nodes_plugins.xml (checked against the list by
// test_plugin_loading).
#include <pluginlib/class_list_macros.hpp>

#include <behavior_core/node_type.h>

#include "action_executors.h"
#include "behavior_nodes_plugins/node_type_list.h"
#include "checkpoint_executor.h"
#include "goto_executor.h"
#include "wait_executor.h"

// behavior_nodes_plugins::WalkActionType and so on, each exported as a behavior_core::NodeType.
#define BEHAVIOR_NODES_PLUGINS_EXPORT(JsonName, Definition, Executor)     \
  namespace behavior_nodes_plugins {                                      \
  using JsonName##Type = behavior_core::NodeTypeOf<Definition, Executor>; \
  }                                                                       \
  PLUGINLIB_EXPORT_CLASS(behavior_nodes_plugins::JsonName##Type, behavior_core::NodeType)

BEHAVIOR_NODES_PLUGINS_TYPES(BEHAVIOR_NODES_PLUGINS_EXPORT)
