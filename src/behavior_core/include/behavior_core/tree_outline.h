#pragma once

#include <string>

#include "behavior_core/behavior_tree.h"

namespace behavior_core {

// The tree as an indented outline: control nodes with their file, leaves with index and executeAfter.
std::string formatOutline(const BehaviorTree& tree);

}  // namespace behavior_core
