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

// A field of a node and the JSON value to give it (TreeEditor::setFields).
struct FieldValue {
  NodeId node_id = kInvalidNodeId;
  std::string field;
  std::string value_json;
};

struct MirrorEditResult {
  EditResult edit;
  // Every field the mirror changed (definition, index in its fields().all()), for the sync to record.
  std::vector<std::pair<NodeDefinition*, std::size_t>> changed_fields;
  // Each changed field's JSON before the mirror, in the same order (for undo, edit_history.h).
  std::vector<std::string> changed_before;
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
  // Puts a definition (a subtree taken out before, say) under the parent; a file root the tree
  // already holds is shared instead, as add() shares it. index -1 appends.
  EditResult insert(NodeId parent_id, int index, NodeDefinition::Ptr definition);
  EditResult remove(NodeId node_id);
  EditResult move(NodeId node_id, NodeId new_parent_id, int index);
  // Mirrors the node and the descendants in its file left <-> right (mirror.h). Refused, with every
  // field as it was, when a field cannot be mirrored or the result would leave a reference dangling
  // that was not dangling before.
  MirrorEditResult mirror(NodeId node_id, const MirrorTable& table);
  // Gives fields their values, all or nothing: refused, with every field as it was, when a node or
  // field is unknown, a value does not fit its field, or the result would leave more references
  // dangling than before. changed: each field written (definition, index), for the sync to record.
  EditResult setFields(const std::vector<FieldValue>& values,
                       std::vector<std::pair<NodeDefinition*, std::size_t>>* changed = nullptr);

 private:
  // Validates the edited definitions; on problems undoes with undo() and returns the first one,
  // else rebuilds the states.
  EditResult commit(const std::function<void()>& undo, NodeId focus);
  // The problems of the whole tree's definitions.
  std::vector<Problem> treeProblems() const;
  // "" when a node may go under parent_id at index, else why not.
  std::string checkPlace(NodeId parent_id, int index) const;

  BehaviorTree& tree_;
  const BehaviorFiles& files_;
};

// "node 7 (Wait 'Pause')", for messages.
std::string describeNode(const NodeState& node);

}  // namespace behavior_core
