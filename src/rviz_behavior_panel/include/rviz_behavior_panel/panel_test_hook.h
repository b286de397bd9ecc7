#pragma once
// Lets a rostest drive a panel inside a real rviz: JSON commands on
// /behavior_panel_test/<name>/command (std_msgs/String) click the panel's own buttons and menu
// actions, select rows and enter values into its generated editors; after each command the panel's
// visible state (rows, message line, selection) comes back on .../state. Created only when the
// environment has BEHAVIOR_PANEL_TEST_HOOKS=1, so operators never carry it.

#include <memory>
#include <string>

#include <ros/ros.h>
#include <std_msgs/String.h>

namespace rviz_behavior_panel {

class BehaviorPanelWidget;

// Whether the environment asks for test hooks (BEHAVIOR_PANEL_TEST_HOOKS=1).
bool testHooksEnabled();
// /behavior_panel_test/<the panel's name, lower case, other characters as '_'>: every panel kind's hook.
std::string testHookNamespace(const std::string& panel_name);

class PanelTestHook {
 public:
  // Null unless BEHAVIOR_PANEL_TEST_HOOKS=1. name: the panel's name, made topic-safe.
  static std::unique_ptr<PanelTestHook> createIfEnabled(BehaviorPanelWidget& panel, const std::string& name);
  PanelTestHook(BehaviorPanelWidget& panel, const std::string& name);

 private:
  void onCommand(const std_msgs::String::ConstPtr& command);

  BehaviorPanelWidget& panel_;
  ros::Subscriber commands_;
  ros::Publisher state_;
};

}  // namespace rviz_behavior_panel
