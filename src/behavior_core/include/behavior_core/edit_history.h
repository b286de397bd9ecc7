#pragma once
// Undo and redo of each operator's own accepted edits (field writes, add, remove, move, mirror),
// kept on the robot beside the tree, so a one-shot behavior_cli and every panel of one operator
// share one history. An undo is a new edit by that operator: field values are written back (the
// sync records them as a new write, so it wins over what is there now, like any later edit) and
// structure goes back through the tree editor (checked like any structural edit). An undo that
// cannot apply any more (its node is gone, the editor refuses it) changes nothing in the tree and
// is dropped from the history. Root controls (auto, step, next index, ...) are commands, not
// authored edits: they are not undone.

#include <cstddef>
#include <deque>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "behavior_core/behavior_tree.h"
#include "behavior_core/tree_editor.h"

namespace behavior_core {

// A subtree's ids, so that the ids others' history holds can follow the subtree when it is put back.
struct IdTree {
  NodeId id = kInvalidNodeId;
  std::vector<IdTree> children;
};

// Where a node is in the tree and what it holds.
struct NodePlace {
  NodeId parent_id = kInvalidNodeId;
  std::size_t index = 0;
  NodeDefinition::Ptr definition;
  IdTree ids;
  bool found() const { return parent_id != kInvalidNodeId; }
};

// One field's JSON value before and after an edit.
struct FieldChange {
  NodeId node_id = kInvalidNodeId;
  std::string field;
  std::string before;
  std::string after;
};

// One step of an operator's history.
struct HistoryStep {
  std::string kind;  // field | add | remove | move | mirror
  NodeId node_id = kInvalidNodeId;
  std::string node;                 // the node's name when the edit was made
  std::string description;          // "node 7 (Wait 'Pause')", when the edit was made
  std::vector<FieldChange> fields;  // field, mirror
  NodePlace place;                  // add, remove: where the node is (was); move: where it went
  NodePlace from;                   // move: where it came from
  double time = 0.0;                // when recorded; a field step takes later writes for kMergeSeconds
};

struct UndoOutcome {
  bool ok = false;
  std::string message;  // what was undone or redone, or why not
  std::string kind;     // the step's kind
  NodeId node_id = kInvalidNodeId;
  std::string node;
  std::string field;          // a one-field step's field
  std::string before, after;  // a one-field step: the value before the undo and the one it wrote
  bool structure_changed = false;
};

// What the executor does around the changes an undo makes.
struct UndoHooks {
  std::function<void(NodeState&)> removing;  // before a subtree leaves the tree (halt it)
  std::function<void(const NodeDefinition&, std::size_t field_index)> field_written;  // for the sync
};

class EditHistory {
 public:
  static constexpr std::size_t kMaxSteps = 100;  // per operator; the oldest go first
  // Writes to one node by one operator closer together than this are one step (a gizmo drag
  // streams a write every 0.2 s).
  static constexpr double kMergeSeconds = 1.0;

  EditHistory(BehaviorTree& tree, TreeEditor& editor) : tree_(tree), editor_(editor) {}

  // Accepted ordinary edits, recorded after they applied; each clears that operator's redo steps.
  // now: seconds on any steady clock.
  void recordFieldWrite(const std::string& operator_id, const FieldChange& change, double now);
  void recordAdd(const std::string& operator_id, NodeId added);
  // Where a node is now: take it before a remove or move, pass it after.
  NodePlace placeOf(NodeId node_id) const;
  void recordRemove(const std::string& operator_id, NodeId removed, NodePlace was);
  void recordMove(const std::string& operator_id, NodeId moved, NodePlace was);
  void recordMirror(const std::string& operator_id, NodeId node_id, const MirrorEditResult& result);
  // A new behavior was loaded: every history ends.
  void clear();

  UndoOutcome undo(const std::string& operator_id, const UndoHooks& hooks) { return step(operator_id, false, hooks); }
  UndoOutcome redo(const std::string& operator_id, const UndoHooks& hooks) { return step(operator_id, true, hooks); }
  std::size_t undoSteps(const std::string& operator_id) const;
  std::size_t redoSteps(const std::string& operator_id) const;

 private:
  struct Stacks {
    std::deque<HistoryStep> undo, redo;
  };
  void push(const std::string& operator_id, HistoryStep step);
  UndoOutcome step(const std::string& operator_id, bool redo, const UndoHooks& hooks);
  // Each returns "" when applied, else why not (and nothing changed).
  std::string writeFields(const std::string& operator_id, HistoryStep& step, bool redo, const UndoHooks& hooks,
                          UndoOutcome& outcome);
  std::string takeOut(HistoryStep& step, const UndoHooks& hooks, UndoOutcome& outcome);
  std::string putBack(HistoryStep& step, UndoOutcome& outcome);
  std::string moveTo(HistoryStep& step, const NodePlace& target, UndoOutcome& outcome);
  void remap(const std::map<NodeId, NodeId>& ids);
  std::string describe(NodeId id) const;

  BehaviorTree& tree_;
  TreeEditor& editor_;
  std::map<std::string, Stacks> stacks_;
  std::map<std::pair<NodeId, std::string>, std::string> last_writer_;  // (node, field) -> operator
};

}  // namespace behavior_core
