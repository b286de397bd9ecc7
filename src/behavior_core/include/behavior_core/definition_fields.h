#pragma once
// A definition's declared fields (and the keys its type does not know) to and from a JSON object.
// Files and sync payloads both use these, so every node type gets both from its declaration.

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "behavior_core/node_definition.h"

namespace behavior_core {

// Adds every declared field (rounded for files; empty notes left out) and then the unknown keys.
void writeFields(const NodeDefinition& definition, nlohmann::ordered_json& object);
std::string fieldsToJson(const NodeDefinition& definition);

// Reads every declared field present in object; missing required fields are problems when
// require_all. Keys other than `ignored` that no field declares become unknown fields (replacing
// the previous ones). Returns one message per problem; fields with problems keep their value.
std::vector<std::string> readFields(NodeDefinition& definition, const nlohmann::ordered_json& object, bool require_all,
                                    const std::vector<std::string>& ignored = {"type", "children"});

}  // namespace behavior_core
