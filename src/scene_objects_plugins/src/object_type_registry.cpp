#include "scene_objects_plugins/object_type_registry.h"

#include "scene_objects_plugins/approach_table.h"
#include "scene_objects_plugins/composite_frame.h"
#include "scene_objects_plugins/detected_object.h"
#include "scene_objects_plugins/door_object.h"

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
    r.add<DetectedObject>("DetectedObject");
    r.add<CompositeFrame>("CompositeFrame");
    r.add<ApproachTable>("ApproachTable");
    r.add<DoorObject>("Door");
    return r;
  }();
  return registry;
}

}  // namespace scene_objects_plugins
