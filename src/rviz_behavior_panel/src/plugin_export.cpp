// The one place the panel is exported to rviz's plugin loader.
#include <pluginlib/class_list_macros.hpp>

#include "rviz_behavior_panel/behavior_panel.h"

PLUGINLIB_EXPORT_CLASS(rviz_behavior_panel::BehaviorPanel, rviz::Panel)
