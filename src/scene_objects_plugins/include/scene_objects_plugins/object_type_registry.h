#pragma once
// Scene object types by name. The executor's scene fills one from pluginlib
// (plugin_object_type_registry.h); tests and fuzz targets register the built-in types directly.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "scene_objects_plugins/scene_object.h"

namespace scene_objects_plugins {

class SceneObjectTypeRegistry {
 public:
  virtual ~SceneObjectTypeRegistry() = default;
  virtual const SceneObjectType* find(const std::string& type_name) const = 0;
  virtual std::vector<std::string> typeNames() const = 0;
  // A new object with its type name set; null for an unknown type.
  std::unique_ptr<SceneObject> create(const std::string& type_name) const;
  std::string knownTypesText() const;  // "A, B"
};

class StaticSceneObjectTypeRegistry : public SceneObjectTypeRegistry {
 public:
  template <class ObjectT>
  void add(const std::string& type_name) {
    types_[type_name] = std::make_shared<SceneObjectTypeOf<ObjectT>>();
  }
  const SceneObjectType* find(const std::string& type_name) const override;
  std::vector<std::string> typeNames() const override;

 private:
  std::map<std::string, std::shared_ptr<const SceneObjectType>> types_;
};

// DetectedObject, CompositeFrame, ApproachTable and Door, by the names their plugins export.
const SceneObjectTypeRegistry& builtinObjectTypes();

}  // namespace scene_objects_plugins
