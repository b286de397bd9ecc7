// The panel's structural edits: each is an executor service call through the replica (add, insert a
// file, delete, move, paste, mirror); the robot's refusal reason is shown on the message line.
#include "rviz_behavior_panel/behavior_panel_widget.h"

#include <QApplication>
#include <QClipboard>

#include <behavior_core/plugin_node_type_registry.h>
#include <behavior_core/ros/operator_replica.h>

#include "rviz_behavior_panel/structure_toolbar.h"
#include "rviz_behavior_panel/subtree_json.h"

namespace rviz_behavior_panel {

using behavior_core::NodeId;
using behavior_core::NodeState;

bool BehaviorPanelWidget::insertAt(NodeId& parent, int& index) const {
  const auto& tree = replica_->replica().tree();
  const NodeState* selected = tree.find(selected_);
  if (selected == nullptr) selected = tree.root();
  if (selected == nullptr) return false;
  if (!selected->isLeaf()) {
    parent = selected->id();
    index = -1;
    return true;
  }
  const NodeState* up = selected->parent();
  parent = up->id();
  index = 0;
  while (up->children()[index].get() != selected) ++index;
  ++index;
  return true;
}

void BehaviorPanelWidget::afterStructureEdit(bool ok, const std::string& message, NodeId select) {
  report(ok ? message : "refused: " + message, !ok);
  if (ok && select != 0) selected_ = select;  // selected when the snapshot shows it
}

void BehaviorPanelWidget::addNode(const QString& type) {
  if (!reachable()) return;
  auto definition = registry_->createDefinition(type.toStdString());
  if (!definition) return report("unknown node type '" + type.toStdString() + "'", true);
  const auto& tree = replica_->replica().tree();
  std::string base = type.toStdString().substr(type.toStdString().find('/') + 1);
  int number = 1;
  while (tree.findByName(base + " " + std::to_string(number))) ++number;
  definition->name = base + " " + std::to_string(number);
  NodeId parent = 0, added = 0;
  int index = -1;
  if (!insertAt(parent, index)) return report("no tree to add to", true);
  std::string message;
  bool ok = replica_->add(parent, index, subtreeJson(*definition), "", message, &added);
  afterStructureEdit(ok, message, added);
}

void BehaviorPanelWidget::insertFile(const QString& file) {
  if (!reachable()) return;
  NodeId parent = 0, added = 0;
  int index = -1;
  if (!insertAt(parent, index)) return report("no tree to insert into", true);
  std::string message;
  bool ok = replica_->add(parent, index, "", file.toStdString(), message, &added);
  afterStructureEdit(ok, message, added);
}

void BehaviorPanelWidget::deleteSelected() {
  if (!reachable()) return;
  if (selected_ == 0) return report("select a node to delete", true);
  std::string message;
  bool ok = replica_->remove(selected_, message);
  afterStructureEdit(ok, message);
}

void BehaviorPanelWidget::moveSelected(int direction) {
  if (!replica_) return report("not connected to an executor", true);
  const auto& tree = replica_->replica().tree();
  const NodeState* node = tree.find(selected_);
  if (node == nullptr) return report("select a node to move", true);
  const NodeState* up = node->parent();
  if (up == nullptr) return report("the root cannot be moved", true);
  int position = 0;
  while (up->children()[position].get() != node) ++position;
  const int count = static_cast<int>(up->children().size());
  NodeId target = up->id();
  int index = position;
  switch (static_cast<MoveDirection>(direction)) {
    case MoveDirection::Up:
      if (position == 0) return report("'" + node->definition().name + "' is already first", true);
      index = position - 1;
      break;
    case MoveDirection::Down:
      if (position + 1 >= count) return report("'" + node->definition().name + "' is already last", true);
      index = position + 1;
      break;
    case MoveDirection::Indent: {
      if (position == 0) return report("no node before '" + node->definition().name + "' to move into", true);
      // The robot decides whether the previous sibling can hold children, and says why not.
      target = up->children()[position - 1]->id();
      index = -1;
      break;
    }
    case MoveDirection::Outdent: {
      const NodeState* grand = up->parent();
      if (grand == nullptr) return report("'" + node->definition().name + "' is already at the top", true);
      target = grand->id();
      index = 0;
      while (grand->children()[index].get() != up) ++index;
      ++index;
      break;
    }
  }
  moveNode(node->id(), target, index);
}

void BehaviorPanelWidget::moveNode(uint node_id, uint new_parent_id, int index) {
  if (!reachable()) return;
  std::string message;
  bool ok = replica_->move(node_id, new_parent_id, index, message);
  afterStructureEdit(ok, message, ok ? node_id : 0);
}

void BehaviorPanelWidget::copySelected() {
  if (!replica_) return report("not connected to an executor", true);
  const NodeState* node = replica_->replica().tree().find(selected_);
  if (node == nullptr) return report("select a node to copy", true);
  const auto& definition = node->definition();
  // A file root is copied as a reference: pasting it shares the one definition.
  clipboard_file_ = definition.filePath();
  clipboard_json_ = clipboard_file_.empty() ? subtreeJson(definition) : "";
  QApplication::clipboard()->setText(
      QString::fromStdString(clipboard_file_.empty() ? clipboard_json_ : clipboard_file_));
  report("copied '" + definition.name + "'", false);
}

void BehaviorPanelWidget::paste() {
  if (!reachable()) return;
  if (clipboard_json_.empty() && clipboard_file_.empty()) return report("nothing copied", true);
  NodeId parent = 0, added = 0;
  int index = -1;
  if (!insertAt(parent, index)) return report("no tree to paste into", true);
  std::string message;
  const auto& tree = replica_->replica().tree();
  std::string json = clipboard_json_.empty() ? "" : renamedCopy(clipboard_json_, [&tree](const std::string& name) {
    return tree.findByName(name) != nullptr;
  });
  bool ok = replica_->add(parent, index, json, clipboard_file_, message, &added);
  afterStructureEdit(ok, message, added);
}

void BehaviorPanelWidget::mirrorSelected() {
  if (!reachable()) return;
  const NodeState* node = replica_->replica().tree().find(selected_);
  if (node == nullptr) return report("select a node to mirror", true);
  const std::string name = node->definition().name;
  std::string message;
  bool ok = replica_->mirror(selected_, message);
  afterStructureEdit(ok, message.empty() && ok ? "mirrored '" + name + "'" : message, ok ? selected_ : 0);
}

}  // namespace rviz_behavior_panel
