#pragma once
// The ROS implementation of RobotLink, hosted by the behavior executor node: frames from tf2, the
// whole-body controller's command topics (/wbc/footsteps, /wbc/body_part_command, /wbc/stop), its
// statuses (/wbc/command_status) and walking limits (/wbc/walking_limits, latched). Callbacks only
// store messages; executors read them on the tick thread.

#include <memory>

#include <ros/node_handle.h>

#include "behavior_core/robot_link.h"

namespace behavior_core {

// A frame whose newest transform to the world is older than max_frame_age seconds (of ROS time:
// sim time under the simulator) is refused as stale. The executor's ~max_frame_age owns it.
constexpr double kDefaultMaxFrameAge = 1.0;
std::unique_ptr<RobotLink> makeRosRobotLink(ros::NodeHandle& node_handle, double max_frame_age = kDefaultMaxFrameAge);

}  // namespace behavior_core
