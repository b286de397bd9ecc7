#include "robot_interface.h"

#include <geometry_msgs/WrenchStamped.h>
#include <sensor_msgs/JointState.h>
#include <tf2_eigen/tf2_eigen.h>

#include <boost/make_shared.hpp>

namespace bullet_sim {
RobotInterface::RobotInterface(ros::NodeHandle& nh, ros::NodeHandle& pnh, const std::string& base_link)
    : base_link_(base_link) {
  pnh.param<std::string>("world_frame", world_frame_, "world");
  // Commands are small and must not be dropped: a deep queue, applied before the next step.
  command_sub_ =
      nh.subscribe("joint_commands", 100, &RobotInterface::onCommand, this, ros::TransportHints().tcpNoDelay());
  joint_state_pub_ = nh.advertise<sensor_msgs::JointState>("joint_states", 10);
  support_pub_ = nh.advertise<geometry_msgs::WrenchStamped>("sim/pelvis_support/wrench", 10);
}

void RobotInterface::onCommand(const behavior_msgs::JointCommand::ConstPtr& msg) {
  pending_.push_back(msg);
  last_command_stamp_ = std::max(last_command_stamp_, msg->header.stamp);
}

void RobotInterface::applyCommands(PhysicsWorld& world) {
  for (const auto& msg : pending_) {
    std::string error;
    if (!world.hasRobot() ||
        !world.servos().command(msg->name, msg->position, msg->velocity, msg->effort, msg->kp, msg->kd, &error))
      ROS_WARN_THROTTLE(1.0, "joint command ignored: %s", world.hasRobot() ? error.c_str() : "no robot");
  }
  pending_.clear();
}

void RobotInterface::publish(const PhysicsWorld& world, const ros::Time& stamp) {
  if (!world.hasRobot()) return;
  // The base pose goes first: a controller woken by the joint states then finds this instant's pose.
  // Once per instant: while physics waits for the first command the same instant is published again
  // and again, and every tf listener would warn of each repeat (TF_REPEATED_DATA) through
  // console_bridge. A thread's first log there can deadlock against a nodelet library being loaded
  // into the same process (the loader's lock against console_bridge's): the controller froze at startup.
  if (!last_base_stamp_ || stamp != *last_base_stamp_) {
    geometry_msgs::TransformStamped base = tf2::eigenToTransform(world.basePose());
    base.header.stamp = stamp;
    base.header.frame_id = world_frame_;
    base.child_frame_id = base_link_;
    tf_.sendTransform(base);
    last_base_stamp_ = stamp;
  }

  // Published by shared pointer: a controller in the same process (nodelets) gets it without a copy.
  world.jointState(q_, qd_);
  const auto js = boost::make_shared<sensor_msgs::JointState>();
  js->header.stamp = stamp;
  js->name = world.jointNames();
  js->position = q_;
  js->velocity = qd_;
  js->effort = world.appliedTorques();
  js->effort.resize(js->name.size(), 0.0);
  joint_state_pub_.publish(js);

  geometry_msgs::WrenchStamped support;
  support.header.stamp = stamp;
  support.header.frame_id = world_frame_;
  const auto [force, torque] = world.pelvisSupportWrench();
  support.wrench.force.x = force.x();
  support.wrench.force.y = force.y();
  support.wrench.force.z = force.z();
  support.wrench.torque.x = torque.x();
  support.wrench.torque.y = torque.y();
  support.wrench.torque.z = torque.z();
  support_pub_.publish(support);
}
}  // namespace bullet_sim
