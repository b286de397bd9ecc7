#include "rviz_behavior_panel/subtree_json.h"

#include <map>
#include <set>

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
      if (!child->filePath().empty())
        children.push_back({{"file", child->filePath()}});
      else
        children.push_back(toJson(*child));
    }
    object["children"] = std::move(children);
  }
  return object;
}
}  // namespace

std::string subtreeJson(const behavior_core::NodeDefinition& definition) { return toJson(definition).dump(); }

std::string renamedCopy(const std::string& subtree_json, const std::function<bool(const std::string&)>& name_taken) {
  nlohmann::ordered_json root = nlohmann::ordered_json::parse(subtree_json, nullptr, false);
  if (!root.is_object()) return subtree_json;
  std::map<std::string, std::string> renamed;
  std::set<std::string> chosen;
  std::function<void(nlohmann::ordered_json&)> rename = [&](nlohmann::ordered_json& node) {
    if (node.contains("name") && node["name"].is_string()) {
      const std::string name = node["name"].get<std::string>();
      if (name_taken(name) || chosen.count(name)) {
        std::string fresh = name + " copy";
        for (int n = 2; name_taken(fresh) || chosen.count(fresh); ++n) fresh = name + " copy " + std::to_string(n);
        renamed[name] = fresh;
        node["name"] = fresh;
      }
      chosen.insert(node["name"].get<std::string>());
    }
    if (node.contains("children"))
      for (auto& child : node["children"]) rename(child);
  };
  rename(root);
  std::function<void(nlohmann::ordered_json&)> follow = [&](nlohmann::ordered_json& node) {
    for (auto& [key, value] : node.items()) {
      if (key == "name" || !value.is_string()) continue;
      auto target = renamed.find(value.get<std::string>());
      if (target != renamed.end()) value = target->second;
    }
    if (node.contains("children"))
      for (auto& child : node["children"]) follow(child);
  };
  follow(root);
  return root.dump();
}

}  // namespace rviz_behavior_panel
