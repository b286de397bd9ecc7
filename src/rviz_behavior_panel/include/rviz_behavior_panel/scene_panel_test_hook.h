#pragma once
// Lets a rostest drive a scene panel inside a real rviz, as PanelTestHook does the behavior panel:
// JSON commands on /behavior_panel_test/<name>/command (std_msgs/String) fill the set-up editors,
// select an object's row and click the panel's own buttons; after each command the panel's visible
// state (the objects table's cells, the status line) comes back on .../state. Created only when the
// environment has BEHAVIOR_PANEL_TEST_HOOKS=1, so operators never carry it.

#include <memory>
#include <string>

#include <ros/ros.h>
#include <std_msgs/String.h>

namespace rviz_behavior_panel {

class ScenePanelWidget;

class ScenePanelTestHook {
 public:
  // Null unless BEHAVIOR_PANEL_TEST_HOOKS=1. name: the panel's name, made topic-safe.
  static std::unique_ptr<ScenePanelTestHook> createIfEnabled(ScenePanelWidget& panel, const std::string& name);
  ScenePanelTestHook(ScenePanelWidget& panel, const std::string& name);

 private:
  void onCommand(const std_msgs::String::ConstPtr& command);

  ScenePanelWidget& panel_;
  ros::Subscriber commands_;
  ros::Publisher state_;
};

}  // namespace rviz_behavior_panel
