#pragma once
// The node types the JSON fuzz target loads, registered directly from behavior_nodes_plugins' one
// list (node_type_list.h): the fuzz targets are built without pluginlib. Control and flow nodes run
// as themselves; action nodes are parsed, validated, serialized and mirrored with their real
// definitions (every field kind, record lists included), and run only in dry runs, so their
// executor here just refuses to command a robot.

#include <behavior_core/node_type_registry.h>

#include "behavior_nodes_plugins/node_type_list.h"
#include "checkpoint_executor.h"
#include "goto_executor.h"
#include "wait_executor.h"

class NoRobotExecutor : public behavior_core::NodeExecutor {
 public:
  using NodeExecutor::NodeExecutor;
  behavior_core::LeafResult start(behavior_core::ExecutionContext&) override {
    return behavior_core::LeafResult::Failed;
  }
};

inline const behavior_core::StaticNodeTypeRegistry& fuzzTypesRegistry() {
  using namespace behavior_core;
  using namespace behavior_nodes_plugins;
  static StaticNodeTypeRegistry instance = [] {
    StaticNodeTypeRegistry r;
#define FUZZ_REGISTER_OFFLINE(JsonName, Definition, Executor) r.add<Definition, Executor>(#JsonName);
#define FUZZ_REGISTER_ACTION(JsonName, Definition, Executor) r.add<Definition, NoRobotExecutor>(#JsonName);
    BEHAVIOR_NODES_PLUGINS_OFFLINE_TYPES(FUZZ_REGISTER_OFFLINE)
    BEHAVIOR_NODES_PLUGINS_ACTION_TYPES(FUZZ_REGISTER_ACTION)
#undef FUZZ_REGISTER_OFFLINE
#undef FUZZ_REGISTER_ACTION
    return r;
  }();
  return instance;
}
