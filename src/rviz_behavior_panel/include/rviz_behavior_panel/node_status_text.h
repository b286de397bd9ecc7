#pragma once
// How one node's live status reads in the panel. Pure functions, so the wording is tested once.

#include <string>

#include <behavior_core/behavior_tree.h>  // node_state.h alone leaves NodeExecutor incomplete

namespace rviz_behavior_panel {

enum class StatusKind { None, Next, Executing, Failed, CannotExecute, Active };

StatusKind statusKind(const behavior_core::NodeState& node);
// progress: fraction of the nominal duration elapsed while executing, or a negative value when unknown.
std::string statusText(const behavior_core::NodeState& node, double progress);
// The label in the tree: a file root by its path ("examples/door/LeverOpening.json"), any other node by name.
std::string nodeLabel(const behavior_core::NodeState& node);

}  // namespace rviz_behavior_panel
