#pragma once
// Node types by their JSON type name. The robot and operator sides fill it from pluginlib
// (PluginNodeTypeRegistry); unit tests may register types directly.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "behavior_core/behavior_tree.h"
#include "behavior_core/node_type.h"

namespace behavior_core {

class NodeTypeRegistry {
 public:
  virtual ~NodeTypeRegistry() = default;
  // Null when no type has that name.
  virtual const NodeType* find(const std::string& type_name) const = 0;
  virtual std::vector<std::string> typeNames() const = 0;

  // A new definition with its type name set; null for an unknown type.
  std::unique_ptr<NodeDefinition> createDefinition(const std::string& type_name) const;
  // "A, B, C", for error messages.
  std::string knownTypesText() const;
};

class StaticNodeTypeRegistry : public NodeTypeRegistry {
 public:
  void add(const std::string& type_name, std::shared_ptr<const NodeType> type) { types_[type_name] = std::move(type); }
  template <class DefinitionT, class ExecutorT>
  void add(const std::string& type_name) {
    add(type_name, std::make_shared<NodeTypeOf<DefinitionT, ExecutorT>>());
  }
  const NodeType* find(const std::string& type_name) const override;
  std::vector<std::string> typeNames() const override;

 private:
  std::map<std::string, std::shared_ptr<const NodeType>> types_;
};

// Executors of the registry's types, each given robot; nodes of unknown types get none.
// registry and robot must outlive the tree.
BehaviorTree::ExecutorFactory makeExecutorFactory(const NodeTypeRegistry& registry, RobotContext& robot);

}  // namespace behavior_core
