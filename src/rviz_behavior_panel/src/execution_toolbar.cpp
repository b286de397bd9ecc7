#include "rviz_behavior_panel/execution_toolbar.h"

#include <QHBoxLayout>
#include <QMenu>
#include <QPushButton>
#include <QSignalBlocker>
#include <QToolButton>

namespace rviz_behavior_panel {

namespace {
QPushButton* button(QWidget* parent, const char* name, const QString& text, const QString& tip,
                    bool checkable = false) {
  auto* created = new QPushButton(text, parent);
  created->setObjectName(name);
  created->setToolTip(tip);
  created->setCheckable(checkable);
  created->setAutoDefault(false);
  return created;
}
}  // namespace

ExecutionToolbar::ExecutionToolbar(QWidget* parent) : QWidget(parent) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(3);
  automatic_ = button(this, "auto", "Auto", "Automatic execution on/off", true);
  auto* step = button(this, "step", "Step", "Trigger the next leaf once");
  auto* stop = button(this, "stop", "Stop", "Stop all: automatic execution off (executing motions finish)");
  auto* reset = button(this, "reset_failures", "Reset failures", "Clear every failure flag");
  concurrency_ = button(this, "concurrency", "Concurrent", "Concurrency on/off", true);
  preview_ = button(this, "preview", "Preview",
                    "Preview mode on/off: actions move the kinematic preview's ghost, the robot holds still "
                    "(switching halts what runs)",
                    true);
  auto* next = button(this, "make_next", "Make next", "Make the selected leaf next for execution (or double-click it)");
  save_ = button(this, "save", "Save", "Save the selected node's file and every file it references (Ctrl+S)");
  load_ = new QToolButton(this);
  load_->setObjectName("load");
  load_->setText("Load");
  load_->setToolTip("Load a behavior in place of the running tree");
  load_->setPopupMode(QToolButton::InstantPopup);
  load_menu_ = new QMenu(load_);
  load_->setMenu(load_menu_);
  for (QWidget* widget :
       std::initializer_list<QWidget*>{automatic_, step, stop, next, reset, concurrency_, preview_, save_, load_})
    layout->addWidget(widget);
  layout->addStretch();

  connect(automatic_, &QPushButton::toggled, this, &ExecutionToolbar::automaticExecutionToggled);
  connect(concurrency_, &QPushButton::toggled, this, &ExecutionToolbar::concurrencyToggled);
  connect(preview_, &QPushButton::toggled, this, &ExecutionToolbar::previewToggled);
  connect(step, &QPushButton::clicked, this, &ExecutionToolbar::stepRequested);
  connect(stop, &QPushButton::clicked, this, &ExecutionToolbar::stopRequested);
  connect(reset, &QPushButton::clicked, this, &ExecutionToolbar::resetFailuresRequested);
  connect(next, &QPushButton::clicked, this, &ExecutionToolbar::makeNextRequested);
  connect(save_, &QPushButton::clicked, this, &ExecutionToolbar::saveRequested);
  connect(load_menu_, &QMenu::aboutToShow, this, &ExecutionToolbar::loadMenuAboutToShow);
}

void ExecutionToolbar::showControls(const behavior_core::RootControls& controls) {
  QSignalBlocker block_automatic(automatic_);
  QSignalBlocker block_concurrency(concurrency_);
  QSignalBlocker block_preview(preview_);
  automatic_->setChecked(controls.automaticExecution);
  concurrency_->setChecked(controls.concurrencyEnabled);
  preview_->setChecked(controls.previewMode);
}

void ExecutionToolbar::setBehaviorFiles(const std::vector<std::string>& files) {
  load_menu_->clear();
  for (const auto& file : files) {
    QString name = QString::fromStdString(file);
    load_menu_->addAction(name, this, [this, name] { emit loadRequested(name); });
  }
}

void ExecutionToolbar::setUnsaved(bool unsaved) { save_->setText(unsaved ? "Save *" : "Save"); }

}  // namespace rviz_behavior_panel
