#include "behavior_core/tree_outline.h"

#include <sstream>

namespace behavior_core {

namespace {

void outline(const NodeState& node, int depth, std::ostringstream& out) {
  const NodeDefinition& definition = node.definition();
  out << std::string(2 * depth, ' ');
  if (node.isLeaf()) out << "[" << node.leaf.index << "] ";
  out << definition.typeName() << " \"" << definition.name << "\"";
  if (node.isLeaf()) out << "  after " << definition.executeAfter;
  if (!definition.filePath().empty()) out << "  (" << definition.filePath() << ")";
  out << '\n';
  for (const auto& child : node.children()) outline(*child, depth + 1, out);
}

}  // namespace

std::string formatOutline(const BehaviorTree& tree) {
  std::ostringstream out;
  if (tree.root() != nullptr) outline(*tree.root(), 0, out);
  return out.str();
}

}  // namespace behavior_core
