#pragma once
// An example third-party node type: everything a plugin author writes is this header, one source
// file and one line in the plugin XML. behavior_core is not edited.

#include <behavior_core/node_definition.h>
#include <behavior_core/node_executor.h>
#include <behavior_core/node_type.h>

namespace behavior_plugin_example {

// Succeeds after `ticks` executor updates: a leaf whose progress is counted, not timed.
class CountTicksDefinition : public behavior_core::ActionDefinition {
 public:
  CountTicksDefinition() { fields().declare("ticks", &ticks).min(1).describe("Updates to wait."); }
  int ticks = 3;
};

class CountTicksExecutor : public behavior_core::TypedExecutor<CountTicksDefinition> {
 public:
  using TypedExecutor::TypedExecutor;
  behavior_core::LeafResult start(behavior_core::ExecutionContext& context) override;
  behavior_core::LeafResult poll(behavior_core::ExecutionContext& context) override;

 private:
  int counted_ = 0;
};

using CountTicksType = behavior_core::NodeTypeOf<CountTicksDefinition, CountTicksExecutor>;

}  // namespace behavior_plugin_example
