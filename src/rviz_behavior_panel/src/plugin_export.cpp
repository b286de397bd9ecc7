// The one place the panels are exported to rviz's plugin loader.
#include <pluginlib/class_list_macros.hpp>

#include "rviz_behavior_panel/behavior_panel.h"
#include "rviz_behavior_panel/replay_panel.h"
#include "rviz_behavior_panel/scene_panel.h"

PLUGINLIB_EXPORT_CLASS(rviz_behavior_panel::BehaviorPanel, rviz::Panel)
PLUGINLIB_EXPORT_CLASS(rviz_behavior_panel::ScenePanel, rviz::Panel)
PLUGINLIB_EXPORT_CLASS(rviz_behavior_panel::ReplayPanel, rviz::Panel)
