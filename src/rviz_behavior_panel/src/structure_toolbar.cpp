#include "rviz_behavior_panel/structure_toolbar.h"

#include <QHBoxLayout>
#include <QMenu>
#include <QToolButton>

namespace rviz_behavior_panel {

namespace {
QToolButton* button(QWidget* parent, const char* name, const QString& text, const QString& tip) {
  auto* created = new QToolButton(parent);
  created->setObjectName(name);
  created->setText(text);
  created->setToolTip(tip);
  return created;
}
}  // namespace

StructureToolbar::StructureToolbar(QWidget* parent) : QWidget(parent) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(3);
  auto* add = button(this, "add", "Add",
                     "Add a node of any registered type after the selection (inside it when it is a control node)");
  add_menu_ = new QMenu(add);
  add->setMenu(add_menu_);
  add->setPopupMode(QToolButton::InstantPopup);
  auto* insert = button(this, "insert_file", "Insert file", "Insert a behavior file by reference");
  file_menu_ = new QMenu(insert);
  insert->setMenu(file_menu_);
  insert->setPopupMode(QToolButton::InstantPopup);
  auto* remove = button(this, "delete", "Delete", "Delete the selected node");
  auto* up = button(this, "move_up", "Up", "Move the selected node up among its siblings");
  auto* down = button(this, "move_down", "Down", "Move the selected node down among its siblings");
  auto* indent = button(this, "indent", "Indent", "Move the selected node into the control node before it");
  auto* outdent = button(this, "outdent", "Outdent", "Move the selected node out of its parent");
  auto* copy = button(this, "copy", "Copy", "Copy the selected subtree");
  auto* paste = button(this, "paste", "Paste", "Paste the copied subtree after the selection");
  auto* mirror = button(this, "mirror", "Mirror", "Mirror the selected subtree left <-> right (sides, names, poses)");
  for (QWidget* widget :
       std::initializer_list<QWidget*>{add, insert, remove, up, down, indent, outdent, copy, paste, mirror})
    layout->addWidget(widget);
  layout->addStretch();

  connect(file_menu_, &QMenu::aboutToShow, this, &StructureToolbar::insertFileMenuAboutToShow);
  connect(remove, &QToolButton::clicked, this, &StructureToolbar::deleteRequested);
  connect(copy, &QToolButton::clicked, this, &StructureToolbar::copyRequested);
  connect(paste, &QToolButton::clicked, this, &StructureToolbar::pasteRequested);
  connect(mirror, &QToolButton::clicked, this, &StructureToolbar::mirrorRequested);
  connect(up, &QToolButton::clicked, this, [this] { emit moveRequested(static_cast<int>(MoveDirection::Up)); });
  connect(down, &QToolButton::clicked, this, [this] { emit moveRequested(static_cast<int>(MoveDirection::Down)); });
  connect(indent, &QToolButton::clicked, this, [this] { emit moveRequested(static_cast<int>(MoveDirection::Indent)); });
  connect(outdent, &QToolButton::clicked, this,
          [this] { emit moveRequested(static_cast<int>(MoveDirection::Outdent)); });
}

void StructureToolbar::setNodeTypes(const std::vector<std::string>& types) {
  add_menu_->clear();
  for (const auto& type : types) {
    QString name = QString::fromStdString(type);
    QAction* action = add_menu_->addAction(name, this, [this, name] { emit addRequested(name); });
    action->setObjectName("add:" + name);
  }
}

void StructureToolbar::setBehaviorFiles(const std::vector<std::string>& files) {
  file_menu_->clear();
  for (const auto& file : files) {
    QString name = QString::fromStdString(file);
    file_menu_->addAction(name, this, [this, name] { emit insertFileRequested(name); });
  }
}

}  // namespace rviz_behavior_panel
