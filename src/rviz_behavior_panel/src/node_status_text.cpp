#include "rviz_behavior_panel/node_status_text.h"

#include <cmath>

namespace rviz_behavior_panel {

using behavior_core::NodeState;

StatusKind statusKind(const NodeState& node) {
  if (!node.isLeaf()) return node.isActive ? StatusKind::Active : StatusKind::None;
  const auto& leaf = node.leaf;
  if (leaf.hasFailed) return StatusKind::Failed;
  if (leaf.isExecuting) return StatusKind::Executing;
  if (leaf.isNextForExecution) return leaf.canExecute ? StatusKind::Next : StatusKind::CannotExecute;
  return StatusKind::None;
}

std::string statusText(const NodeState& node, double progress) {
  switch (statusKind(node)) {
    case StatusKind::Failed: return "failed";
    case StatusKind::Executing: {
      if (progress < 0) return "executing";
      int percent = static_cast<int>(std::lround(std::min(progress, 9.99) * 100.0));
      return "executing " + std::to_string(percent) + "%";
    }
    case StatusKind::Next: return "next";
    case StatusKind::CannotExecute:
      return node.leaf.cannotExecuteReason.empty() ? "cannot execute"
                                                   : "cannot execute: " + node.leaf.cannotExecuteReason;
    case StatusKind::Active: return "active";
    case StatusKind::None: break;
  }
  return "";
}

std::string nodeLabel(const NodeState& node) {
  const auto& definition = node.definition();
  if (!definition.filePath().empty()) return definition.filePath();
  return definition.name;
}

}  // namespace rviz_behavior_panel
