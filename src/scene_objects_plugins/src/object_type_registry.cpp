#include "scene_objects_plugins/object_type_registry.h"

#include "scene_objects_plugins/object_type_list.h"

namespace scene_objects_plugins {

std::unique_ptr<SceneObject> SceneObjectTypeRegistry::create(const std::string& type_name) const {
  const SceneObjectType* type = find(type_name);
  if (type == nullptr) return nullptr;
  auto object = type->create();
  object->setTypeName(type_name);
  return object;
}

std::string SceneObjectTypeRegistry::knownTypesText() const {
  std::string text;
  for (const auto& name : typeNames()) text += (text.empty() ? "" : ", ") + name;
  return text.empty() ? "none" : text;
}

const SceneObjectType* StaticSceneObjectTypeRegistry::find(const std::string& type_name) const {
  auto it = types_.find(type_name);
  return it == types_.end() ? nullptr : it->second.get();
}

std::vector<std::string> StaticSceneObjectTypeRegistry::typeNames() const {
  std::vector<std::string> names;
  for (const auto& entry : types_) names.push_back(entry.first);
  return names;
}

const SceneObjectTypeRegistry& builtinObjectTypes() {
  static const StaticSceneObjectTypeRegistry registry = [] {
    StaticSceneObjectTypeRegistry r;
#define ADD_OBJECT_TYPE(JsonName, ObjectClass) r.add<ObjectClass>(#JsonName);
    SCENE_OBJECTS_PLUGINS_OBJECT_TYPES(ADD_OBJECT_TYPE)
#undef ADD_OBJECT_TYPE
    return r;
  }();
  return registry;
}

}  // namespace scene_objects_plugins
