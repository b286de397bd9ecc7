#pragma once

#include <behavior_core/node_executor.h>

#include "behavior_nodes_plugins/wait_definition.h"

namespace behavior_nodes_plugins {

class WaitExecutor : public behavior_core::TypedExecutor<WaitDefinition> {
 public:
  using TypedExecutor::TypedExecutor;
  behavior_core::LeafResult start(behavior_core::ExecutionContext& context) override;
  behavior_core::LeafResult poll(behavior_core::ExecutionContext& context) override;

 private:
  double started_at_ = 0.0;
};

}  // namespace behavior_nodes_plugins
