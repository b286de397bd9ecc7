#pragma once
// A definition and its subtree as the JSON a behavior file holds: children that are file roots
// stay references ({"file": ...}). Copy and paste send this to the executor's add_node service,
// and unsaved-change marks compare it.

#include <string>

#include <behavior_core/node_definition.h>

namespace rviz_behavior_panel {

std::string subtreeJson(const behavior_core::NodeDefinition& definition);

}  // namespace rviz_behavior_panel
