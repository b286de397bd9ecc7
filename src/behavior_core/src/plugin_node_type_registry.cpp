#include "behavior_core/plugin_node_type_registry.h"

#include <map>

#include <pluginlib/class_loader.hpp>

namespace behavior_core {

struct PluginNodeTypeRegistry::Impl {
  // Declared before the instances so it outlives them: their code lives in its libraries.
  pluginlib::ClassLoader<NodeType> loader{"behavior_core", "behavior_core::NodeType"};
  std::map<std::string, std::shared_ptr<NodeType>> types;
  std::vector<std::string> errors;
};

PluginNodeTypeRegistry::PluginNodeTypeRegistry() : impl_(std::make_unique<Impl>()) {
  for (const auto& lookup_name : impl_->loader.getDeclaredClasses()) {
    try {
      impl_->types[lookup_name] = impl_->loader.createSharedInstance(lookup_name);
    } catch (const pluginlib::PluginlibException& error) {
      impl_->errors.push_back("node type '" + lookup_name + "' failed to load: " + error.what());
    }
  }
}

PluginNodeTypeRegistry::~PluginNodeTypeRegistry() { impl_->types.clear(); }

const NodeType* PluginNodeTypeRegistry::find(const std::string& type_name) const {
  auto it = impl_->types.find(type_name);
  return it == impl_->types.end() ? nullptr : it->second.get();
}

std::vector<std::string> PluginNodeTypeRegistry::typeNames() const {
  std::vector<std::string> names;
  for (const auto& [name, type] : impl_->types) names.push_back(name);
  return names;
}

const std::vector<std::string>& PluginNodeTypeRegistry::loadErrors() const { return impl_->errors; }

}  // namespace behavior_core
