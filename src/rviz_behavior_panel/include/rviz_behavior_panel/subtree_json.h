#pragma once
// A definition and its subtree as the JSON a behavior file holds: children that are file roots
// stay references ({"file": ...}). Copy and paste send this to the executor's add_node service,
// and unsaved-change marks compare it.

#include <functional>
#include <string>

#include <behavior_core/node_definition.h>

namespace rviz_behavior_panel {

std::string subtreeJson(const behavior_core::NodeDefinition& definition);

// A copy of subtree JSON to paste: each node whose name is taken gets "<name> copy" (or
// "<name> copy N"), and references inside the copy (executeAfter, goto targets: any string field equal
// to a renamed name) follow, so the copy waits for its own leaves, not the originals'. Names in the
// tree are references, so a paste must never duplicate one.
std::string renamedCopy(const std::string& subtree_json, const std::function<bool(const std::string&)>& name_taken);

}  // namespace rviz_behavior_panel
