#include "rviz_behavior_panel/subtree_json.h"

#include <nlohmann/json.hpp>

#include <behavior_core/definition_fields.h>

namespace rviz_behavior_panel {

namespace {
nlohmann::ordered_json toJson(const behavior_core::NodeDefinition& definition) {
  nlohmann::ordered_json object = nlohmann::ordered_json::object();
  object["type"] = definition.typeName();
  behavior_core::writeFields(definition, object);
  if (!definition.isLeaf()) {
    nlohmann::ordered_json children = nlohmann::ordered_json::array();
    for (const auto& child : definition.children()) {
      if (!child->filePath().empty()) children.push_back({{"file", child->filePath()}});
      else children.push_back(toJson(*child));
    }
    object["children"] = std::move(children);
  }
  return object;
}
}  // namespace

std::string subtreeJson(const behavior_core::NodeDefinition& definition) { return toJson(definition).dump(); }

}  // namespace rviz_behavior_panel
