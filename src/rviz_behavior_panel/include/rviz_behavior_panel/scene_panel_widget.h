#pragma once
// The behavior scene as operators see it (issue 15's scene panel): the privileged objects (name,
// type, frozen, ready or why not, age of their perception) and the persistent detections (id,
// class, stable, confidence, age, last seen), from the robot's behavior_msgs/SceneState; set up,
// freeze, unfreeze, delete and clear go out as behavior_msgs/EditScene requests through the
// sender it is given, and the robot's answer is shown. No ROS node here: the rviz ScenePanel (or a
// test) connects it, so it runs offscreen in a unit test.

#include <functional>

#include <QWidget>

#include <behavior_msgs/EditScene.h>
#include <behavior_msgs/SceneState.h>

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTableWidget;

namespace rviz_behavior_panel {

class ScenePanelWidget : public QWidget {
  Q_OBJECT
 public:
  using EditSender = std::function<void(const behavior_msgs::EditScene::Request&)>;

  explicit ScenePanelWidget(QWidget* parent = nullptr);
  void setEditSender(EditSender sender) { sender_ = std::move(sender); }
  void setSource(const QString& executor);  // shown in the header
  void showState(const behavior_msgs::SceneState& state);
  void showEditResult(bool success, const QString& message);

  QTableWidget* objects() const { return objects_; }
  QTableWidget* detections() const { return detections_; }
  QLabel* status() const { return status_; }
  QLineEdit* setupName() const { return setup_name_; }
  QComboBox* setupType() const { return setup_type_; }
  QLineEdit* setupFields() const { return setup_fields_; }
  QPushButton* button(const QString& operation) const;  // setup, freeze, unfreeze, delete, clear

 private:
  void send(const std::string& operation);
  QString selectedObject() const;

  EditSender sender_;
  QLabel* header_;
  QTableWidget* objects_;
  QTableWidget* detections_;
  QLabel* status_;
  QLineEdit* setup_name_;
  QComboBox* setup_type_;
  QLineEdit* setup_fields_;
  QPushButton *setup_, *freeze_, *unfreeze_, *delete_, *clear_;
};

}  // namespace rviz_behavior_panel
