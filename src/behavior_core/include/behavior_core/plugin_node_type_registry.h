#pragma once
// Every node type exported to pluginlib for base class behavior_core::NodeType, by lookup name.

#include <memory>
#include <string>
#include <vector>

#include "behavior_core/node_type_registry.h"

namespace behavior_core {

class PluginNodeTypeRegistry : public NodeTypeRegistry {
 public:
  // Loads every declared type. A type whose library fails to load is left out; see loadErrors().
  PluginNodeTypeRegistry();
  ~PluginNodeTypeRegistry() override;

  const NodeType* find(const std::string& type_name) const override;
  std::vector<std::string> typeNames() const override;
  const std::vector<std::string>& loadErrors() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace behavior_core
