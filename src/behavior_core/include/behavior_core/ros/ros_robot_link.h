#pragma once
// The ROS implementation of RobotLink, hosted by the behavior executor node: frames from tf2, the
// whole-body controller's command topics (/wbc/footsteps, /wbc/body_part_command, /wbc/stop), its
// statuses (/wbc/command_status) and walking limits (/wbc/walking_limits, latched). Callbacks only
// store messages; executors read them on the tick thread.

#include <memory>
#include <string>

#include <ros/node_handle.h>

#include "behavior_core/robot_link.h"

namespace behavior_core {

// A frame whose newest transform to the world is older than max_frame_age seconds (of ROS time:
// sim time under the simulator) is refused as stale. The executor's ~max_frame_age owns it.
constexpr double kDefaultMaxFrameAge = 1.0;

// Where a link finds its controller and its robot. The defaults are the robot's; the kinematic
// preview's controller listens under its own namespace (/preview/wbc) and publishes its ghost's
// frames under a prefix ("preview/"): a frame the ghost has ("preview/left_sole_frame") is used in
// place of the robot's, any other (the world, scene/door) is the same for both.
struct RobotLinkNames {
  std::string controller_namespace = "/wbc";
  std::string robot_frame_prefix;
};

// A tf2 buffer with its listener. Links of one process share one (the robot's and the preview's
// link see the same tf tree), so that /tf is received and kept once.
class TfFrames;
std::shared_ptr<TfFrames> makeTfFrames();

// frames: none creates the link's own.
std::unique_ptr<RobotLink> makeRosRobotLink(ros::NodeHandle& node_handle, double max_frame_age = kDefaultMaxFrameAge,
                                            const RobotLinkNames& names = {}, std::shared_ptr<TfFrames> frames = {});

}  // namespace behavior_core
