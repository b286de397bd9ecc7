#pragma once
// The ROS implementation of RobotLink: tf2 for frames, the whole-body controller's topics.

#include <memory>

#include "behavior_nodes_plugins/robot_link.h"

namespace behavior_nodes_plugins {

// The ROS link when ros::init has run in this process (the behavior executor), else null.
std::shared_ptr<RobotLink> makeRosRobotLinkIfRosIsUp();

}  // namespace behavior_nodes_plugins
