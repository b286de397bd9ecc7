#pragma once
// The RobotLink node executors get in an executor that has a kinematic preview: the robot's own
// link, or while preview mode is on the preview's (its controller under /preview/wbc, its ghost's
// frames), so that every action node previews unchanged. The executor switches it, and only
// between ticks with nothing running (behavior_executor.cpp halts the tree first), so a command
// sent on one link is never polled or stopped on the other. No ROS.

#include "behavior_core/robot_link.h"

namespace behavior_core {

class PreviewRobotLink : public RobotLink {
 public:
  PreviewRobotLink(RobotLink& robot, RobotLink& preview) : robot_(robot), preview_(preview) {}

  bool previewing() const { return previewing_; }
  void setPreviewing(bool on) { previewing_ = on; }

  std::string frameProblem(const std::string& frame) const override { return active().frameProblem(frame); }
  bool lookupPose(const std::string& frame, Eigen::Isometry3d& pose_in_world, std::string& error) const override {
    return active().lookupPose(frame, pose_in_world, error);
  }
  bool controllerListening(CommandTopic topic) const override { return active().controllerListening(topic); }
  std::string commandTopicName(CommandTopic topic) const override { return active().commandTopicName(topic); }
  void send(const behavior_msgs::FootstepPlan& plan) override { active().send(plan); }
  void send(const behavior_msgs::BodyPartCommand& command) override { active().send(command); }
  void send(const behavior_msgs::WbcStop& stop) override { active().send(stop); }
  std::optional<behavior_msgs::CommandStatus> latestStatus(const std::string& command_id) const override {
    return active().latestStatus(command_id);
  }
  std::optional<behavior_msgs::WalkingLimits> walkingLimits() const override { return active().walkingLimits(); }

 private:
  RobotLink& active() const { return previewing_ ? preview_ : robot_; }

  RobotLink& robot_;
  RobotLink& preview_;
  bool previewing_ = false;
};

}  // namespace behavior_core
