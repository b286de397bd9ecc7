// BehaviorPanelWidget in read-only mode, for a replayed run (ReplayPanelWidget): the editing
// controls are hidden and the inspector shows fields without editing them. The player refuses any
// edit that still gets through (a double-click, a shortcut), and the message line says why.
#include <QAbstractItemView>
#include <QTreeView>

#include "rviz_behavior_panel/authority_bar.h"
#include "rviz_behavior_panel/behavior_panel_widget.h"
#include "rviz_behavior_panel/execution_toolbar.h"
#include "rviz_behavior_panel/node_inspector.h"
#include "rviz_behavior_panel/structure_toolbar.h"

namespace rviz_behavior_panel {

void BehaviorPanelWidget::setReadOnly(bool read_only) {
  execution_->setVisible(!read_only);
  structure_->setVisible(!read_only);
  authority_->setVisible(!read_only);
  inspector_->setEnabled(!read_only);
  view_->setDragDropMode(read_only ? QAbstractItemView::NoDragDrop : QAbstractItemView::DragDrop);
  view_->setContextMenuPolicy(read_only ? Qt::NoContextMenu : Qt::CustomContextMenu);
}

}  // namespace rviz_behavior_panel
