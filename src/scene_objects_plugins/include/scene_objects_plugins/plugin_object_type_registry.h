#pragma once
// Every scene object type exported to pluginlib for base class scene_objects_plugins::SceneObjectType
// (from any package: <scene_objects_plugins plugin="..."/> in its package.xml), by lookup name.

#include <memory>
#include <string>
#include <vector>

#include "scene_objects_plugins/object_type_registry.h"

namespace scene_objects_plugins {

class PluginSceneObjectTypeRegistry : public SceneObjectTypeRegistry {
 public:
  // Loads every declared type; one whose library fails to load is left out (loadErrors()).
  PluginSceneObjectTypeRegistry();
  ~PluginSceneObjectTypeRegistry() override;
  const SceneObjectType* find(const std::string& type_name) const override;
  std::vector<std::string> typeNames() const override;
  const std::vector<std::string>& loadErrors() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace scene_objects_plugins
