#pragma once

#include <behavior_core/node_executor.h>

namespace behavior_nodes_plugins {

class CheckpointExecutor : public behavior_core::NodeExecutor {
 public:
  using NodeExecutor::NodeExecutor;
  behavior_core::LeafResult start(behavior_core::ExecutionContext&) override {
    return behavior_core::LeafResult::Succeeded;
  }
};

}  // namespace behavior_nodes_plugins
