#pragma once
// The `wbc` node: a thin ROS wrapper around WholeBodyController. Callbacks only convert and hand
// messages over; a control thread runs one controller tick per /joint_states message (500 Hz of
// sim time), reads the base pose from tf, publishes /joint_commands and /wbc/command_status, and
// at startup its walking limits (/wbc/walking_limits, latched).

#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <behavior_msgs/BodyPartCommand.h>
#include <behavior_msgs/CommandStatus.h>
#include <behavior_msgs/FootstepPlan.h>
#include <behavior_msgs/JointCommand.h>
#include <behavior_msgs/WbcStop.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include "humanoid_wbc/whole_body_controller.h"

namespace humanoid_wbc {

class WbcNode {
 public:
  WbcNode(ros::NodeHandle& nh, ros::NodeHandle& pnh);
  ~WbcNode();
  bool ok() const { return controller_ != nullptr; }

 private:
  // What the callbacks hand to the control thread, applied at the start of its next tick.
  struct Inbox {
    std::vector<PartCommand> commands;
    std::vector<behavior_msgs::FootstepPlan::ConstPtr> plans;
    std::vector<std::vector<std::string>> stops;
    std::vector<CommandStatusUpdate> refusals;
  };

  void onJointState(const sensor_msgs::JointState::ConstPtr& msg);
  void onBodyPartCommand(const behavior_msgs::BodyPartCommand::ConstPtr& msg);
  void onFootsteps(const behavior_msgs::FootstepPlan::ConstPtr& msg);
  void onStop(const behavior_msgs::WbcStop::ConstPtr& msg);
  void controlLoop();
  void tick(const sensor_msgs::JointState& state);
  void applyInbox(Inbox& inbox);
  bool resolve(const FramePose& pose, Eigen::Isometry3d* world, std::string* error) const;
  void publishTargets(const JointTargets& targets, const ros::Time& stamp);
  void publishStatus(const CommandStatusUpdate& update);
  void publishBalance();

  std::string world_frame_, base_frame_;
  std::unique_ptr<WholeBodyController> controller_;
  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  ros::Subscriber joint_state_sub_, command_sub_, footstep_sub_, stop_sub_;
  ros::Publisher joint_command_pub_, status_pub_, walking_limits_pub_, balance_pub_;
  long balance_ticks_ = 0;

  std::mutex mutex_;
  std::condition_variable wake_;
  sensor_msgs::JointState::ConstPtr latest_state_;
  Inbox inbox_;
  bool shutting_down_ = false;
  std::thread control_thread_;

  std::vector<int> state_to_model_;  // joint_states index -> model joint, built on the first message
  behavior_msgs::JointCommand command_msg_;
  double tick_us_sum_ = 0.0;
  long tick_count_ = 0;
  bool debug_ = false;
};

}  // namespace humanoid_wbc
