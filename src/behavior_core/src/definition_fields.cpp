#include "behavior_core/definition_fields.h"

#include <algorithm>

#include <nlohmann/json.hpp>

namespace behavior_core {

using nlohmann::ordered_json;

void writeFields(const NodeDefinition& definition, ordered_json& object) {
  for (const auto& field : definition.fields().all()) {
    ordered_json value;
    field->write(value);
    if (field->spec().omit_when_empty && value.is_string() && value.get_ref<const std::string&>().empty()) continue;
    object[field->name()] = std::move(value);
  }
  for (const auto& [key, text] : definition.unknownFields()) object[key] = ordered_json::parse(text);
}

std::string fieldsToJson(const NodeDefinition& definition) {
  ordered_json object = ordered_json::object();
  writeFields(definition, object);
  return object.dump();
}

std::vector<std::string> readFields(NodeDefinition& definition, const ordered_json& object, bool require_all,
                                    const std::vector<std::string>& ignored) {
  std::vector<std::string> problems;
  for (const auto& field : definition.fields().all()) {
    auto value = object.find(field->name());
    if (value == object.end()) {
      if (require_all && field->spec().required) problems.push_back("missing field '" + field->name() + "'");
      continue;
    }
    std::string error = field->read(*value);
    if (!error.empty()) problems.push_back("field '" + field->name() + "': " + error);
  }
  definition.unknownFields().clear();
  for (const auto& [key, value] : object.items()) {
    if (std::find(ignored.begin(), ignored.end(), key) != ignored.end()) continue;
    if (definition.fields().find(key) != nullptr) continue;
    definition.unknownFields().emplace_back(key, value.dump());
  }
  return problems;
}

}  // namespace behavior_core
