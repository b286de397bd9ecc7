#pragma once
// The rviz scene panel: a ScenePanelWidget on the executor's behavior scene ("Executor" in the rviz
// config, default /behavior_executor): its state from <executor>/scene/state, edits through the
// robot's <executor>/scene/edit service, called off the GUI thread so a slow robot never freezes
// rviz. Several operators' panels see the same scene.

#include <future>
#include <memory>
#include <vector>

#include <QTimer>

#include <ros/ros.h>
#include <rviz/panel.h>

#include <behavior_msgs/EditScene.h>
#include <behavior_msgs/SceneState.h>

#include "rviz_behavior_panel/async_service_call.h"

namespace rviz_behavior_panel {

class ScenePanelWidget;
class ScenePanelTestHook;

class ScenePanel : public rviz::Panel {
  Q_OBJECT
 public:
  explicit ScenePanel(QWidget* parent = nullptr);
  ~ScenePanel() override;

  void onInitialize() override;
  void load(const rviz::Config& config) override;
  void save(rviz::Config config) const override;

 private:
  void connectToExecutor();
  void collectReplies();

  ScenePanelWidget* widget_;
  std::unique_ptr<ScenePanelTestHook> test_hook_;
  QString executor_ = "/behavior_executor";
  ros::NodeHandle node_handle_;
  ros::Subscriber state_subscriber_;
  std::vector<std::future<ServiceReply>> pending_;
  QTimer reply_timer_;
};

}  // namespace rviz_behavior_panel
