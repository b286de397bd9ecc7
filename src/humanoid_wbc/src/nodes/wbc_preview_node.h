#pragma once
// The `wbc_preview` node: the kinematic preview of the whole-body controller, as the paper's
// operators use it to see where an action would take the robot before running it. In its own
// namespace (preview/) it takes the robot controller's command topics (preview/wbc/*, through
// controller_topics.h) and runs the same controller core on a kinematic robot (kinematic_robot.h):
// no simulator, no physics, nothing sent to the robot's joints. Its state drives a ghost robot:
// preview/joint_states and, on tf, every link of the model as <tf_prefix>/<link> in the world frame
// (rviz: a RobotModel display with TF Prefix "preview" and Robot Description
// "preview/robot_description").
//
// Until its first command after a reset (preview/wbc/reset, std_msgs/Empty; the executor sends one
// whenever preview mode switches) the ghost follows the robot: /joint_states and the base on tf.
// That first command starts the kinematic controller from where the robot stands at that moment.

#include <memory>
#include <string>
#include <vector>

#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Empty.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include "controller_topics.h"
#include "humanoid_wbc/whole_body_controller.h"

namespace humanoid_wbc {

class WbcPreviewNode {
 public:
  WbcPreviewNode(ros::NodeHandle& nh, ros::NodeHandle& pnh);
  bool ok() const { return ghost_ != nullptr; }

 private:
  void onRobotJoints(const sensor_msgs::JointState::ConstPtr& msg);
  void onReset(const std_msgs::Empty::ConstPtr&);
  void update(const ros::TimerEvent&);
  // The robot's measured state now (joints from /joint_states, base from tf); false when either
  // is missing, with the reason.
  bool robotState(MeasuredState* state, std::string* why);
  bool startFromRobot(double now, std::string* why);
  bool resolve(const FramePose& pose, Eigen::Isometry3d* world, std::string* error) const;
  std::string ghostFrame(const std::string& frame) const;  // the ghost's own frame when tf has it
  void publishGhost(const Eigen::Isometry3d& base, const Eigen::VectorXd& q, const ros::Time& stamp);

  std::string urdf_, world_frame_, base_frame_, tf_prefix_;
  ControllerParameters parameters_;
  double tick_ = 0.002;                              // s of controller time per kinematic step
  double following_period_ = 0.1;                    // s between ghost updates while it follows the robot
  std::unique_ptr<RobotModel> ghost_;                // the ghost's link poses
  std::unique_ptr<WholeBodyController> controller_;  // while previewing; none while following
  MeasuredState state_;
  ros::Time last_ghost_;

  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  tf2_ros::TransformBroadcaster broadcaster_;
  std::unique_ptr<ControllerTopics> topics_;
  ros::Subscriber robot_joints_sub_, reset_sub_;
  ros::Publisher joint_state_pub_;
  ros::Timer timer_;
  sensor_msgs::JointState::ConstPtr robot_joints_;
  std::vector<int> state_to_model_;
};

}  // namespace humanoid_wbc
