#pragma once
// Structural edits of a running tree (add, remove, move, mirror). Each is checked before and after:
// an edit that would leave a dangling reference, a cycle or an invalid position is refused with the
// reason, and the tree is left as it was.

#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "behavior_core/behavior_files.h"
#include "behavior_core/behavior_tree.h"
#include "behavior_core/mirror.h"

namespace behavior_core {

struct EditResult {
  bool ok = false;
  std::string message;
  NodeId node_id = kInvalidNodeId;

  static EditResult refused(std::string reason) { return {false, std::move(reason), kInvalidNodeId}; }
};

struct MirrorEditResult {
  EditResult edit;
  // Every field the mirror changed (definition, index in its fields().all()), for the sync to record.
  std::vector<std::pair<NodeDefinition*, std::size_t>> changed_fields;
  std::size_t mirrored_nodes = 0;
  // Children that are the root of another file, kept as they were (mirror those on their own).
  std::vector<std::string> kept_files;
};

class TreeEditor {
 public:
  TreeEditor(BehaviorTree& tree, const BehaviorFiles& files) : tree_(tree), files_(files) {}

  // A node from its JSON definition, or a file reference (shared with any other reference to it).
  // index -1 appends.
  EditResult add(NodeId parent_id, int index, const std::string& definition_json, const std::string& file);
  EditResult remove(NodeId node_id);
  EditResult move(NodeId node_id, NodeId new_parent_id, int index);
  // Mirrors the node and the descendants in its file left <-> right (mirror.h). Refused, with every
  // field as it was, when a field cannot be mirrored or the result would leave a reference dangling
  // that was not dangling before.
  MirrorEditResult mirror(NodeId node_id, const MirrorTable& table);

 private:
  // Validates the edited definitions; on problems undoes with undo() and returns the first one,
  // else rebuilds the states.
  EditResult commit(const std::function<void()>& undo, NodeId focus);
  // The problems of the whole tree's definitions.
  std::vector<Problem> treeProblems() const;

  BehaviorTree& tree_;
  const BehaviorFiles& files_;
};

// "node 7 (Wait 'Pause')", for messages.
std::string describeNode(const NodeState& node);

}  // namespace behavior_core
