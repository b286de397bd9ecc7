#pragma once
// The live tree as a Qt item model. It keeps its own rows (ids, labels, status), so a view never
// holds pointers into the replica, which rebuilds its states on topology changes. refresh() resets
// the model only when the layout changed, and otherwise signals just the rows whose text changed:
// at 30 snapshots a second, a 500-node tree costs the UI thread a string comparison per node.

#include <unordered_map>
#include <vector>

#include <QAbstractItemModel>

#include <behavior_core/behavior_tree.h>

#include "rviz_behavior_panel/node_status_text.h"

namespace rviz_behavior_panel {

class TreeItemModel : public QAbstractItemModel {
  Q_OBJECT
 public:
  enum Column { NameColumn, IndexColumn, TypeColumn, StatusColumn, ColumnCount };
  static constexpr int NodeIdRole = Qt::UserRole + 1;
  static constexpr int StatusKindRole = Qt::UserRole + 2;

  explicit TreeItemModel(QObject* parent = nullptr);

  // now: seconds on any steady clock, for progress against the nominal duration.
  // dirty: file roots with unsaved changes (marked with '*').
  // Returns true when the layout changed (the model was reset).
  bool refresh(const behavior_core::BehaviorTree& tree, double now,
               const std::vector<const behavior_core::NodeDefinition*>& dirty = {});

  QModelIndex indexOfNode(behavior_core::NodeId id, int column = 0) const;
  behavior_core::NodeId nodeIdAt(const QModelIndex& index) const;
  int rowCountTotal() const { return static_cast<int>(rows_.size()); }
  // The text shown in one cell, for tests and the test hook.
  QString cellText(behavior_core::NodeId id, Column column) const;

  // Drag and drop moves nodes: a drop asks the robot (moveRequested) and changes nothing here; the
  // next snapshot shows the move, or the panel shows why the robot refused it.
  Qt::ItemFlags flags(const QModelIndex& index) const override;
  Qt::DropActions supportedDropActions() const override { return Qt::MoveAction; }
  QStringList mimeTypes() const override;
  QMimeData* mimeData(const QModelIndexList& indexes) const override;
  bool dropMimeData(const QMimeData* data, Qt::DropAction action, int row, int column,
                    const QModelIndex& parent) override;

  QModelIndex index(int row, int column, const QModelIndex& parent = QModelIndex()) const override;
  QModelIndex parent(const QModelIndex& child) const override;
  int rowCount(const QModelIndex& parent = QModelIndex()) const override;
  int columnCount(const QModelIndex& parent = QModelIndex()) const override { return ColumnCount; }
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

 signals:
  // index: the position among new_parent's children once the node is taken out (-1: last),
  // as the executor's move_node service counts.
  void moveRequested(uint node_id, uint new_parent_id, int index);

 private:
  struct Row {
    behavior_core::NodeId id = 0;
    int parent = -1;   // row number in rows_, -1 for the root
    int position = 0;  // place among its parent's children
    std::vector<int> children;
    QString texts[ColumnCount];
    QString tooltip;
    StatusKind kind = StatusKind::None;
    bool dirty = false;
    bool control = false;
  };
  bool sameLayout(const behavior_core::BehaviorTree& tree) const;
  void describe(const behavior_core::NodeState& node, double now, bool dirty, Row& row);
  double progressOf(const behavior_core::NodeState& node, double now);

  std::vector<Row> rows_;  // depth-first, like BehaviorTree::nodes()
  std::unordered_map<behavior_core::NodeId, int> row_of_;
  std::unordered_map<behavior_core::NodeId, double> executing_since_;
};

}  // namespace rviz_behavior_panel
