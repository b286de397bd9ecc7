// Shared by the node's rostests: waiting on a condition in wall time (sim time may stand still).
#pragma once

#include <ros/ros.h>

#include <functional>

namespace bullet_sim::test {

// Polls `done` every 10 ms until it holds (true) or wall_seconds pass (false).
inline bool waitFor(const std::function<bool()>& done, double wall_seconds = 20.0) {
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(wall_seconds);
  while (ros::WallTime::now() < end && ros::ok()) {
    if (done()) return true;
    ros::WallDuration(0.01).sleep();
  }
  return false;
}

}  // namespace bullet_sim::test
