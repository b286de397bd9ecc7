#pragma once
// Execution controls: automatic execution, single step, stop, reset failures, concurrency, make the
// selected leaf next, and save/load. The toolbar only emits intents; the panel turns them into
// root-field writes and service calls. Buttons carry object names so tests can find and click them.

#include <string>
#include <vector>

#include <QWidget>

#include <behavior_core/behavior_tree.h>

class QMenu;
class QPushButton;
class QToolButton;

namespace rviz_behavior_panel {

class ExecutionToolbar : public QWidget {
  Q_OBJECT
 public:
  explicit ExecutionToolbar(QWidget* parent = nullptr);

  // Shows the robot's root fields without emitting anything.
  void showControls(const behavior_core::RootControls& controls);
  void setBehaviorFiles(const std::vector<std::string>& files);
  void setUnsaved(bool unsaved);

 signals:
  void automaticExecutionToggled(bool on);
  void stepRequested();
  void stopRequested();
  void resetFailuresRequested();
  void concurrencyToggled(bool on);
  void previewToggled(bool on);
  void makeNextRequested();
  void saveRequested();
  void loadMenuAboutToShow();
  void loadRequested(QString file);

 private:
  QPushButton* automatic_;
  QPushButton* concurrency_;
  QPushButton* preview_;
  QPushButton* save_;
  QToolButton* load_;
  QMenu* load_menu_;
};

}  // namespace rviz_behavior_panel
