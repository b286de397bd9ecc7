#pragma once
// The `wbc` node (the `wbc` executable, or the humanoid_wbc/Wbc nodelet beside the simulator's):
// a thin ROS wrapper around WholeBodyController. Callbacks only convert and hand
// messages over (its command topics: controller_topics.h); a control thread runs one controller tick per /joint_states
// message (500 Hz of sim time), reads the base pose from tf, publishes /joint_commands and /wbc/command_status, and at
// startup its walking limits (/wbc/walking_limits, latched). The control thread itself serves the joint states' and
// tf's callback queues, waiting on them: the tick starts when the state arrives and takes the base pose as soon as it
// is in, with no thread between (the simulator's lockstep waits on this round trip).

#include <atomic>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <behavior_msgs/JointCommand.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include "controller_topics.h"
#include "humanoid_wbc/whole_body_controller.h"

namespace humanoid_wbc {

class WbcNode {
 public:
  WbcNode(ros::NodeHandle& nh, ros::NodeHandle& pnh);
  ~WbcNode();
  bool ok() const { return controller_ != nullptr; }

 private:
  void onJointState(const sensor_msgs::JointState::ConstPtr& msg);
  void controlLoop();
  void tick(const sensor_msgs::JointState& state);
  bool resolve(const FramePose& pose, Eigen::Isometry3d* world, std::string* error) const;
  void publishTargets(const JointTargets& targets, const ros::Time& stamp);
  void publishBalance();

  std::string world_frame_, base_frame_;
  // Served by the control thread; declared before what subscribes to them, so they outlive it.
  // All served by the control thread, none by a nodelet manager's shared workers (which other
  // nodelets may keep busy): commands reach the inbox even while those are.
  ros::CallbackQueue state_queue_, tf_queue_, command_queue_;
  std::unique_ptr<WholeBodyController> controller_;
  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  std::unique_ptr<ControllerTopics> topics_;
  ros::Subscriber joint_state_sub_;
  ros::Publisher joint_command_pub_, balance_pub_;
  long balance_ticks_ = 0;

  sensor_msgs::JointState::ConstPtr latest_state_;  // control thread only
  std::atomic<bool> shutting_down_{false};
  std::thread control_thread_;

  std::vector<int> state_to_model_;       // joint_states index -> model joint, built on the first message
  std::vector<std::string> joint_names_;  // of each command, the model's order
  double tick_us_sum_ = 0.0;
  long tick_count_ = 0;
  bool debug_ = false;
};

}  // namespace humanoid_wbc
