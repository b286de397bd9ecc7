#include "behavior_core/node_type_registry.h"

namespace behavior_core {

std::unique_ptr<NodeDefinition> NodeTypeRegistry::createDefinition(const std::string& type_name) const {
  const NodeType* type = find(type_name);
  if (type == nullptr) return nullptr;
  auto definition = type->createDefinition();
  definition->setTypeName(type_name);
  return definition;
}

std::string NodeTypeRegistry::knownTypesText() const {
  std::string text;
  for (const auto& name : typeNames()) text += (text.empty() ? "" : ", ") + name;
  return text.empty() ? "none; are the node type plugins built and sourced?" : text;
}

const NodeType* StaticNodeTypeRegistry::find(const std::string& type_name) const {
  auto it = types_.find(type_name);
  return it == types_.end() ? nullptr : it->second.get();
}

std::vector<std::string> StaticNodeTypeRegistry::typeNames() const {
  std::vector<std::string> names;
  for (const auto& [name, type] : types_) names.push_back(name);
  return names;
}

}  // namespace behavior_core

namespace behavior_core {

BehaviorTree::ExecutorFactory makeExecutorFactory(const NodeTypeRegistry& registry, RobotContext& robot) {
  return [&registry, &robot](NodeState& state) -> std::unique_ptr<NodeExecutor> {
    const NodeType* type = registry.find(state.definition().typeName());
    return type ? type->createExecutor(state, robot) : nullptr;
  };
}

}  // namespace behavior_core
