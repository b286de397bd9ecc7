#include "scene_objects_plugins/plugin_object_type_registry.h"

#include <map>

#include <pluginlib/class_loader.hpp>

namespace scene_objects_plugins {

struct PluginSceneObjectTypeRegistry::Impl {
  // Declared before the types so it outlives them: their code lives in its libraries.
  pluginlib::ClassLoader<SceneObjectType> loader{"scene_objects_plugins", "scene_objects_plugins::SceneObjectType"};
  std::map<std::string, std::shared_ptr<SceneObjectType>> types;
  std::vector<std::string> errors;
};

PluginSceneObjectTypeRegistry::PluginSceneObjectTypeRegistry() : impl_(std::make_unique<Impl>()) {
  for (const auto& lookup_name : impl_->loader.getDeclaredClasses()) {
    try {
      impl_->types[lookup_name] = impl_->loader.createSharedInstance(lookup_name);
    } catch (const pluginlib::PluginlibException& error) {
      impl_->errors.push_back("scene object type '" + lookup_name + "' failed to load: " + error.what());
    }
  }
}

PluginSceneObjectTypeRegistry::~PluginSceneObjectTypeRegistry() { impl_->types.clear(); }

const SceneObjectType* PluginSceneObjectTypeRegistry::find(const std::string& type_name) const {
  auto it = impl_->types.find(type_name);
  return it == impl_->types.end() ? nullptr : it->second.get();
}

std::vector<std::string> PluginSceneObjectTypeRegistry::typeNames() const {
  std::vector<std::string> names;
  for (const auto& entry : impl_->types) names.push_back(entry.first);
  return names;
}

const std::vector<std::string>& PluginSceneObjectTypeRegistry::loadErrors() const { return impl_->errors; }

}  // namespace scene_objects_plugins
