// The robot's ROS face: joint commands in (/joint_commands), joint states out (/joint_states),
// the floating base as a tf (world -> base link, a perfect state estimator), and the pelvis
// support's wrench (/sim/pelvis_support/wrench) so its help is never hidden.
#pragma once

#include "bullet_sim/physics_world.h"

#include <behavior_msgs/JointCommand.h>
#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>

#include <deque>
#include <optional>

namespace bullet_sim {
class RobotInterface {
 public:
  RobotInterface(ros::NodeHandle& nh, ros::NodeHandle& pnh, const std::string& base_link);

  // Applies the commands received since the last call (in arrival order).
  void applyCommands(PhysicsWorld& world);
  void publish(const PhysicsWorld& world, const ros::Time& stamp);
  bool commandPending() const { return !pending_.empty(); }
  // Latest header stamp of a received command (lockstep: the controller answered that state).
  ros::Time lastCommandStamp() const { return last_command_stamp_; }

 private:
  void onCommand(const behavior_msgs::JointCommand::ConstPtr& msg);

  std::string world_frame_, base_link_;
  ros::Subscriber command_sub_;
  ros::Publisher joint_state_pub_, support_pub_;
  tf2_ros::TransformBroadcaster tf_;
  std::deque<behavior_msgs::JointCommand::ConstPtr> pending_;
  std::vector<double> q_, qd_;
  ros::Time last_command_stamp_;
  std::optional<ros::Time> last_base_stamp_;  // of the base pose last sent
};
}  // namespace bullet_sim
