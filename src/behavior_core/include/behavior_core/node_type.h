#pragma once
// The pluginlib base class for node types. A node type is a definition class (its fields) and an
// executor class (its robot-side behavior); NodeTypeOf joins them, so a plugin is one line:
//   using BlinkType = behavior_core::NodeTypeOf<BlinkDefinition, BlinkExecutor>;
//   PLUGINLIB_EXPORT_CLASS(my_pkg::BlinkType, behavior_core::NodeType)

#include <memory>

#include "behavior_core/node_definition.h"
#include "behavior_core/node_executor.h"

namespace behavior_core {

class NodeType {
 public:
  virtual ~NodeType() = default;
  virtual std::unique_ptr<NodeDefinition> createDefinition() const = 0;
  // Robot side only. The state's definition was created by createDefinition() of this type; robot
  // is the world the executor acts in and outlives it.
  virtual std::unique_ptr<NodeExecutor> createExecutor(NodeState& state, RobotContext& robot) const = 0;
};

template <class DefinitionT, class ExecutorT>
class NodeTypeOf : public NodeType {
 public:
  std::unique_ptr<NodeDefinition> createDefinition() const override { return std::make_unique<DefinitionT>(); }
  std::unique_ptr<NodeExecutor> createExecutor(NodeState& state, RobotContext& robot) const override {
    return std::make_unique<ExecutorT>(state, robot);
  }
};

}  // namespace behavior_core
