#pragma once
// Structural edits of a running tree (add, remove, move). Each is checked before and after: an edit
// that would leave a dangling reference, a cycle or an invalid position is refused with the reason,
// and the tree is left as it was.

#include <functional>
#include <string>

#include "behavior_core/behavior_files.h"
#include "behavior_core/behavior_tree.h"

namespace behavior_core {

struct EditResult {
  bool ok = false;
  std::string message;
  NodeId node_id = kInvalidNodeId;

  static EditResult refused(std::string reason) { return {false, std::move(reason), kInvalidNodeId}; }
};

class TreeEditor {
 public:
  TreeEditor(BehaviorTree& tree, const BehaviorFiles& files) : tree_(tree), files_(files) {}

  // A node from its JSON definition, or a file reference (shared with any other reference to it).
  // index -1 appends.
  EditResult add(NodeId parent_id, int index, const std::string& definition_json, const std::string& file);
  EditResult remove(NodeId node_id);
  EditResult move(NodeId node_id, NodeId new_parent_id, int index);

 private:
  // Validates the edited definitions; on problems undoes with undo() and returns the first one,
  // else rebuilds the states.
  EditResult commit(const std::function<void()>& undo, NodeId focus);

  BehaviorTree& tree_;
  const BehaviorFiles& files_;
};

// "node 7 (Wait 'Pause')", for messages.
std::string describeNode(const NodeState& node);

}  // namespace behavior_core
