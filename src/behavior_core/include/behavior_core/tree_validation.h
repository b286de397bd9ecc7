#pragma once
// Checks that need the whole tree: references by name (executeAfter, node-reference fields) must
// name a node, an earlier leaf for executeAfter, and a name that only one definition uses.

#include <string>
#include <vector>

#include "behavior_core/node_definition.h"
#include "behavior_core/problem.h"

namespace behavior_core {

// Problems name the top file top_label and referenced files behaviors_root/their path.
std::vector<Problem> validateReferences(const NodeDefinition& root, const std::string& top_label,
                                        const std::string& behaviors_root);

// "Door/Open/Turn lever": names from a file's root node, "#i" for an unnamed i-th child.
std::string nodePathSegment(const NodeDefinition& node, std::size_t index_in_parent);

}  // namespace behavior_core
