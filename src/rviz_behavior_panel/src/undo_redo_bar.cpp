#include "rviz_behavior_panel/undo_redo_bar.h"

#include <chrono>

#include <QHBoxLayout>
#include <QAction>
#include <QToolButton>

namespace rviz_behavior_panel {

UndoRedoBar::UndoRedoBar(QWidget* shortcut_scope, QWidget* parent)
    : QWidget(parent), undo_(new QToolButton(this)), redo_(new QToolButton(this)) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(3);
  // One action each: its button, its keys (anywhere in the panel) and the test hook's trigger.
  const struct {
    QToolButton* button;
    const char* name;
    const char* text;
    const char* tip;
    QList<QKeySequence> keys;
    void (UndoRedoBar::*slot)();
  } actions[] = {
      {undo_, "undo", "Undo", "Undo your last edit on the robot (Ctrl+Z)", {QKeySequence::Undo}, &UndoRedoBar::undo},
      {redo_,
       "redo",
       "Redo",
       "Redo the edit you undid last (Ctrl+Shift+Z)",
       {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)},
       &UndoRedoBar::redo},
  };
  for (const auto& entry : actions) {
    auto* action = new QAction(entry.text, shortcut_scope);
    action->setObjectName(QString(entry.name) + "_action");
    action->setToolTip(entry.tip);
    action->setShortcuts(entry.keys);
    action->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    shortcut_scope->addAction(action);
    connect(action, &QAction::triggered, this, entry.slot);
    entry.button->setObjectName(entry.name);
    entry.button->setDefaultAction(action);
    layout->addWidget(entry.button);
  }
  connect(&poll_, &QTimer::timeout, this, &UndoRedoBar::collect);
}

UndoRedoBar::~UndoRedoBar() {
  if (pending_.valid()) pending_.wait();  // the call holds nothing of ours
}

void UndoRedoBar::setReplica(behavior_core::OperatorReplica* replica, std::function<bool()> ready, Report report) {
  replica_ = replica;
  ready_ = std::move(ready);
  report_ = std::move(report);
}

void UndoRedoBar::start(bool redo) {
  const std::string verb = redo ? "redo" : "undo";
  if (replica_ == nullptr) {
    if (report_) report_(verb + ": not connected to an executor", true);
    return;
  }
  if (pending_.valid()) return report_(verb + ": the last undo or redo is still on its way", true);
  if (ready_ && !ready_()) return;
  // The lease first, as every edit of this panel asks for it; then the call, off this thread.
  std::string message;
  if (!replica_->holdsAuthority() && !replica_->requestAuthority(message))
    return report_(verb + " refused: " + message, true);
  pending_ = std::async(std::launch::async, replica_->undoCall(redo));
  undo_->defaultAction()->setEnabled(false);
  redo_->defaultAction()->setEnabled(false);
  report_((redo ? "redoing" : "undoing") + std::string(" your last edit..."), false);
  poll_.start(20);
}

void UndoRedoBar::collect() {
  if (!pending_.valid() || pending_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
  poll_.stop();
  const auto reply = pending_.get();
  undo_->defaultAction()->setEnabled(true);
  redo_->defaultAction()->setEnabled(true);
  if (report_) report_(reply.message, !reply.success);
}

}  // namespace rviz_behavior_panel
