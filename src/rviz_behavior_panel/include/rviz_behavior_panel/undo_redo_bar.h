#pragma once
// Undo and redo of the operator's own edits on the robot (behavior_core edit_history.h, the
// executor's ~undo): "Undo" and "Redo" buttons and Ctrl+Z / Ctrl+Shift+Z (Ctrl+Y too) anywhere in
// the panel but a text editor being typed in, which keeps its own text undo. The history is the
// robot's, per operator id, so the CLI and every panel of one operator share it. The service call
// runs off the GUI thread; the robot's answer (what was undone, or why not) goes to the report.

#include <functional>
#include <future>
#include <string>

#include <QTimer>
#include <QWidget>

#include <behavior_core/ros/operator_replica.h>

class QToolButton;

namespace rviz_behavior_panel {

class UndoRedoBar : public QWidget {
  Q_OBJECT
 public:
  // The shortcuts serve keyboard focus anywhere inside shortcut_scope (the panel).
  UndoRedoBar(QWidget* shortcut_scope, QWidget* parent);
  ~UndoRedoBar() override;  // waits for a call in flight

  using Report = std::function<void(const std::string& text, bool refused)>;
  // ready: false (having reported why) when the robot cannot be asked now. Null replica: none.
  void setReplica(behavior_core::OperatorReplica* replica, std::function<bool()> ready, Report report);
  bool busy() const { return pending_.valid(); }

 public slots:
  void undo() { start(false); }
  void redo() { start(true); }

 private:
  void start(bool redo);
  void collect();

  behavior_core::OperatorReplica* replica_ = nullptr;
  std::function<bool()> ready_;
  Report report_;
  QToolButton* undo_;
  QToolButton* redo_;
  std::future<behavior_core::OperatorReplica::UndoReply> pending_;
  QTimer poll_;
};

}  // namespace rviz_behavior_panel
