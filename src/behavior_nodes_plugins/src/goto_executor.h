#pragma once

#include <behavior_core/node_executor.h>

#include "behavior_nodes_plugins/goto_definition.h"

namespace behavior_nodes_plugins {

class GotoExecutor : public behavior_core::TypedExecutor<GotoDefinition> {
 public:
  using TypedExecutor::TypedExecutor;
  behavior_core::LeafResult start(behavior_core::ExecutionContext& context) override;
};

}  // namespace behavior_nodes_plugins
