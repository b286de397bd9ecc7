#pragma once
// What node executors need from the robot, without ROS headers: frames from tf2, the whole-body
// controller's command topics, its status reports and its walking limits. The behavior executor
// node hosts the ROS implementation (behavior_core/ros/ros_robot_link.h); behavior_tool dry-run an
// offline one (offline_robot.h); tests a fake. Executors reach it through their RobotContext.

#include <optional>
#include <string>

#include <Eigen/Geometry>

#include <behavior_msgs/BodyPartCommand.h>
#include <behavior_msgs/CommandStatus.h>
#include <behavior_msgs/FootstepPlan.h>
#include <behavior_msgs/WalkingLimits.h>
#include <behavior_msgs/WbcStop.h>

namespace behavior_core {

// The frame every resolved pose is sent in.
constexpr const char* kWorldFrame = "world";

enum class CommandTopic { Footsteps, BodyPartCommand };
// "/wbc/footsteps", "/wbc/body_part_command".
inline const char* topicName(CommandTopic topic) {
  return topic == CommandTopic::Footsteps ? "/wbc/footsteps" : "/wbc/body_part_command";
}
// Where the controller publishes its walking limits (latched).
constexpr const char* kWalkingLimitsTopic = "/wbc/walking_limits";

class RobotLink {
 public:
  virtual ~RobotLink() = default;

  // Why frame cannot be used now, empty when it can: it is not in the tf tree, or it is stale (its
  // newest transform to the world is older than the link allows), so that a frame whose publisher
  // died is never taken for a fresh one. Cheap: called for every action leaf on every tick.
  virtual std::string frameProblem(const std::string& frame) const = 0;
  bool hasFrame(const std::string& frame) const { return frameProblem(frame).empty(); }
  // The latest pose of frame in the world frame; false with the reason when tf2 cannot give it or
  // it is stale.
  virtual bool lookupPose(const std::string& frame, Eigen::Isometry3d& pose_in_world, std::string& error) const = 0;

  // Whether a controller subscribes to the topic and its statuses reach this link (cheap, every
  // tick): a command sent before both are connected would go unanswered until its timeout.
  virtual bool controllerListening(CommandTopic topic) const = 0;
  // The topic's name on this link, for messages (a preview link's are under its namespace).
  virtual std::string commandTopicName(CommandTopic topic) const { return topicName(topic); }
  virtual void send(const behavior_msgs::FootstepPlan& plan) = 0;
  virtual void send(const behavior_msgs::BodyPartCommand& command) = 0;
  virtual void send(const behavior_msgs::WbcStop& stop) = 0;
  // The latest status the controller reported for command_id, if any.
  virtual std::optional<behavior_msgs::CommandStatus> latestStatus(const std::string& command_id) const = 0;

  // The limits the controller published; none until it has.
  virtual std::optional<behavior_msgs::WalkingLimits> walkingLimits() const = 0;
};

}  // namespace behavior_core
