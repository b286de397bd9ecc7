#include "rviz_behavior_panel/tree_item_model.h"

#include <QBrush>
#include <QColor>
#include <QFont>
#include <QMimeData>

namespace rviz_behavior_panel {

using behavior_core::BehaviorTree;
using behavior_core::NodeId;
using behavior_core::NodeState;

TreeItemModel::TreeItemModel(QObject* parent) : QAbstractItemModel(parent) {}

bool TreeItemModel::sameLayout(const BehaviorTree& tree) const {
  const auto& nodes = tree.nodes();
  if (nodes.size() != rows_.size()) return false;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (nodes[i]->id() != rows_[i].id || nodes[i]->children().size() != rows_[i].children.size()) return false;
  }
  return true;
}

double TreeItemModel::progressOf(const NodeState& node, double now) {
  if (!node.leaf.isExecuting) {
    executing_since_.erase(node.id());
    return -1.0;
  }
  // The snapshot carries no start time; the first snapshot that shows the leaf executing stands in.
  auto [since, inserted] = executing_since_.emplace(node.id(), now);
  double nominal = node.definition().nominalDuration();
  return nominal > 0 ? (now - since->second) / nominal : -1.0;
}

void TreeItemModel::describe(const NodeState& node, double now, bool dirty, Row& row) {
  const auto& definition = node.definition();
  QString label = QString::fromStdString(nodeLabel(node));
  if (dirty) label += " *";
  row.texts[NameColumn] = label;
  row.texts[IndexColumn] = node.isLeaf() ? QString::number(node.leaf.index) : QString();
  row.texts[TypeColumn] = QString::fromStdString(definition.typeName());
  row.kind = statusKind(node);
  row.texts[StatusColumn] = QString::fromStdString(statusText(node, node.isLeaf() ? progressOf(node, now) : -1.0));
  row.dirty = dirty;
  row.control = !node.isLeaf();
  QString tooltip = QString::fromStdString(definition.name);
  if (!definition.filePath().empty()) tooltip += "\nfile: " + QString::fromStdString(definition.filePath());
  if (node.isLeaf()) tooltip += "\nexecute after: " + QString::fromStdString(definition.executeAfter);
  if (!definition.notes.empty()) tooltip += "\n" + QString::fromStdString(definition.notes);
  auto log = node.log.entries();
  if (!log.empty()) tooltip += "\nlast log: " + QString::fromStdString(log.back().text);
  row.tooltip = tooltip;
}

bool TreeItemModel::refresh(const BehaviorTree& tree, double now,
                            const std::vector<const behavior_core::NodeDefinition*>& dirty) {
  auto isDirty = [&](const NodeState& node) {
    for (const auto* definition : dirty)
      if (definition == &node.definition()) return true;
    return false;
  };
  const auto& nodes = tree.nodes();
  if (!sameLayout(tree)) {
    beginResetModel();
    rows_.assign(nodes.size(), Row{});
    row_of_.clear();
    for (std::size_t i = 0; i < nodes.size(); ++i) row_of_[nodes[i]->id()] = static_cast<int>(i);
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      Row& row = rows_[i];
      row.id = nodes[i]->id();
      const NodeState* parent = nodes[i]->parent();
      row.parent = parent ? row_of_[parent->id()] : -1;
      for (const auto& child : nodes[i]->children()) {
        rows_[row_of_[child->id()]].position = static_cast<int>(row.children.size());
        row.children.push_back(row_of_[child->id()]);
      }
      describe(*nodes[i], now, isDirty(*nodes[i]), row);
    }
    endResetModel();
    return true;
  }
  // Same layout: compare and signal contiguous runs of changed sibling rows only.
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    Row fresh;
    describe(*nodes[i], now, isDirty(*nodes[i]), fresh);
    Row& row = rows_[i];
    bool changed = row.kind != fresh.kind || row.tooltip != fresh.tooltip;
    for (int c = 0; c < ColumnCount && !changed; ++c) changed = row.texts[c] != fresh.texts[c];
    if (!changed) continue;
    for (int c = 0; c < ColumnCount; ++c) row.texts[c] = std::move(fresh.texts[c]);
    row.tooltip = std::move(fresh.tooltip);
    row.kind = fresh.kind;
    row.dirty = fresh.dirty;
    QModelIndex first = createIndex(row.position, 0, static_cast<quintptr>(i));
    emit dataChanged(first, first.siblingAtColumn(ColumnCount - 1));
  }
  return false;
}

namespace {
const char* kNodeMime = "application/x-behavior-node-id";
}

Qt::ItemFlags TreeItemModel::flags(const QModelIndex& index) const {
  if (!index.isValid()) return Qt::NoItemFlags;
  const Row& row = rows_[index.internalId()];
  Qt::ItemFlags flags = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
  if (row.parent >= 0) flags |= Qt::ItemIsDragEnabled;
  if (row.control) flags |= Qt::ItemIsDropEnabled;
  return flags;
}

QStringList TreeItemModel::mimeTypes() const { return {kNodeMime}; }

QMimeData* TreeItemModel::mimeData(const QModelIndexList& indexes) const {
  if (indexes.isEmpty()) return nullptr;
  auto* data = new QMimeData;
  data->setData(kNodeMime, QByteArray::number(nodeIdAt(indexes.first())));
  return data;
}

bool TreeItemModel::dropMimeData(const QMimeData* data, Qt::DropAction action, int row, int,
                                 const QModelIndex& parent) {
  if (action != Qt::MoveAction || !data || !data->hasFormat(kNodeMime) || !parent.isValid()) return false;
  bool ok = false;
  NodeId id = data->data(kNodeMime).toUInt(&ok);
  auto moved = row_of_.find(id);
  if (!ok || moved == row_of_.end()) return false;
  const Row& source = rows_[moved->second];
  int index = row;  // -1: dropped onto the parent itself
  // Qt counts the target row with the node still in place; the service counts without it.
  if (index >= 0 && source.parent == static_cast<int>(parent.internalId()) && source.position < index) --index;
  emit moveRequested(id, nodeIdAt(parent), index);
  return false;  // nothing moves until the robot says so
}

QModelIndex TreeItemModel::indexOfNode(NodeId id, int column) const {
  auto found = row_of_.find(id);
  if (found == row_of_.end()) return {};
  return createIndex(rows_[found->second].position, column, static_cast<quintptr>(found->second));
}

NodeId TreeItemModel::nodeIdAt(const QModelIndex& index) const {
  if (!index.isValid() || index.internalId() >= rows_.size()) return 0;
  return rows_[index.internalId()].id;
}

QString TreeItemModel::cellText(NodeId id, Column column) const {
  auto found = row_of_.find(id);
  return found == row_of_.end() ? QString() : rows_[found->second].texts[column];
}

QModelIndex TreeItemModel::index(int row, int column, const QModelIndex& parent) const {
  if (column < 0 || column >= ColumnCount || row < 0) return {};
  if (!parent.isValid()) return rows_.empty() || row != 0 ? QModelIndex() : createIndex(0, column, quintptr(0));
  const Row& up = rows_[parent.internalId()];
  if (row >= static_cast<int>(up.children.size())) return {};
  return createIndex(row, column, static_cast<quintptr>(up.children[row]));
}

QModelIndex TreeItemModel::parent(const QModelIndex& child) const {
  if (!child.isValid()) return {};
  int up = rows_[child.internalId()].parent;
  if (up < 0) return {};
  return createIndex(rows_[up].position, 0, static_cast<quintptr>(up));
}

int TreeItemModel::rowCount(const QModelIndex& parent) const {
  if (!parent.isValid()) return rows_.empty() ? 0 : 1;
  if (parent.column() != 0) return 0;
  return static_cast<int>(rows_[parent.internalId()].children.size());
}

QVariant TreeItemModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid()) return {};
  const Row& row = rows_[index.internalId()];
  switch (role) {
    case Qt::DisplayRole: return row.texts[index.column()];
    case Qt::ToolTipRole: return row.tooltip;
    case NodeIdRole: return QVariant::fromValue<uint>(row.id);
    case StatusKindRole: return static_cast<int>(row.kind);
    case Qt::FontRole:
      if (index.column() == NameColumn && (row.dirty || !row.children.empty() || row.parent < 0)) {
        QFont font;
        font.setBold(row.dirty);
        font.setItalic(!row.dirty && row.parent < 0);
        return font;
      }
      return {};
    case Qt::BackgroundRole:
      switch (row.kind) {
        case StatusKind::Next: return QBrush(QColor(200, 220, 255));
        case StatusKind::Executing: return QBrush(QColor(190, 240, 190));
        case StatusKind::Failed: return QBrush(QColor(255, 190, 190));
        case StatusKind::CannotExecute: return QBrush(QColor(255, 230, 180));
        default: return {};
      }
    default: return {};
  }
}

QVariant TreeItemModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case NameColumn: return "Node";
    case IndexColumn: return "#";
    case TypeColumn: return "Type";
    case StatusColumn: return "Status";
  }
  return {};
}

}  // namespace rviz_behavior_panel
