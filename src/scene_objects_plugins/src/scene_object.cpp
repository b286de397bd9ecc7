#include "scene_objects_plugins/scene_object.h"

#include <nlohmann/json.hpp>

namespace scene_objects_plugins {

using behavior_core::Unit;
using nlohmann::ordered_json;

SceneObject::SceneObject() {
  fields_.declare("name", &name).describe("The object's name: its frame is scene/<name>.");
  fields_.declare("timeout", &timeout, Unit::Seconds)
      .min(0.0)
      .optional()
      .describe("Perception older than this makes the object stale.");
  fields_.declare("frozen", &frozen).optional().describe("Keep the frames as they are (never stale).");
}

const ObjectFrame* SceneObject::frame(const std::string& part) const {
  for (const auto& f : frames_) {
    if (f.part == part) return &f;
  }
  return nullptr;
}

void writeObjectFields(const SceneObject& object, ordered_json& out) {
  out["type"] = object.typeName();
  for (const auto& field : object.fields().all()) {
    ordered_json value;
    field->write(value);
    out[field->name()] = std::move(value);
  }
}

std::vector<std::string> readObjectFields(SceneObject& object, const ordered_json& in, bool require_all) {
  std::vector<std::string> problems;
  if (!in.is_object()) return {"an object definition must be a JSON object"};
  for (const auto& field : object.fields().all()) {
    auto value = in.find(field->name());
    if (value == in.end()) {
      if (require_all && field->spec().required) problems.push_back("missing field '" + field->name() + "'");
      continue;
    }
    std::string error = field->read(*value);
    if (!error.empty()) problems.push_back("field '" + field->name() + "': " + error);
  }
  for (const auto& item : in.items()) {
    if (item.key() != "type" && object.fields().find(item.key()) == nullptr) {
      problems.push_back("unknown field '" + item.key() + "' for " + object.typeName());
    }
  }
  return problems;
}

}  // namespace scene_objects_plugins
