#pragma once
// What the action executors need from the robot, without ROS: frames from tf2, the whole-body
// controller's command topics and its status reports, and its walking limits. The executor
// process gets the ROS implementation (src/ros_robot_link.cpp) on first use; tests install a fake.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include <behavior_msgs/BodyPartCommand.h>
#include <behavior_msgs/CommandStatus.h>
#include <behavior_msgs/FootstepPlan.h>
#include <behavior_msgs/WbcStop.h>

#include "behavior_nodes_plugins/walking_limits.h"

namespace behavior_nodes_plugins {

// The frame every resolved pose is sent in.
constexpr const char* kWorldFrame = "world";

enum class CommandTopic { Footsteps, BodyPartCommand };
// "/wbc/footsteps", "/wbc/body_part_command".
const char* topicName(CommandTopic topic);

class RobotLink {
 public:
  virtual ~RobotLink() = default;

  // Cheap: called for every action leaf on every tick.
  virtual bool hasFrame(const std::string& frame) const = 0;
  // The latest pose of frame in the world frame; false with the reason when tf2 cannot give it.
  virtual bool lookupPose(const std::string& frame, Eigen::Isometry3d& pose_in_world, std::string& error) const = 0;

  // Whether a controller subscribes to the topic (cheap, every tick).
  virtual bool controllerListening(CommandTopic topic) const = 0;
  virtual void send(const behavior_msgs::FootstepPlan& plan) = 0;
  virtual void send(const behavior_msgs::BodyPartCommand& command) = 0;
  virtual void send(const behavior_msgs::WbcStop& stop) = 0;
  // The latest status the controller reported for command_id, if any.
  virtual std::optional<behavior_msgs::CommandStatus> latestStatus(const std::string& command_id) const = 0;

  virtual WalkingLimits walkingLimits() const = 0;
  // The robot's mirror-table signs for a joint group ("arm", "hand", ...); empty when unknown.
  virtual std::vector<double> jointMirrorSigns(const std::string& group) const = 0;
};

// The link the executors use. The first call in a process where ROS is initialized creates the
// ROS implementation; before that (or without ROS) a link with no frames and no controller.
RobotLink& robotLink();
// Replaces the process-wide link (tests); null goes back to the default.
void setRobotLink(std::shared_ptr<RobotLink> link);

}  // namespace behavior_nodes_plugins
