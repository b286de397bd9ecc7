// joint_hold: the stand-in controller for benchmarks and bring-up. It commands every joint of
// the robot to its home pose with the robot file's hold gains, once, latched; the servos keep
// the command until another controller sends its own.
#include "bullet_sim/robot_config.h"

#include <behavior_msgs/JointCommand.h>
#include <ros/ros.h>
#include <urdf_parser/urdf_parser.h>

int main(int argc, char** argv) {
  ros::init(argc, argv, "joint_hold");
  ros::NodeHandle nh, pnh("~");
  std::string robot_file;
  if (!pnh.getParam("robot_file", robot_file)) {
    ROS_FATAL("joint_hold: ~robot_file is required");
    return 1;
  }
  const bullet_sim::RobotConfig config = bullet_sim::loadRobotConfig(robot_file);
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(config.urdf_xml);
  behavior_msgs::JointCommand command;
  for (const auto& [name, joint] : model->joints_) {
    if (joint->type != urdf::Joint::REVOLUTE && joint->type != urdf::Joint::CONTINUOUS) continue;
    const bullet_sim::JointTarget target = config.holdTarget(name);
    command.name.push_back(name);
    command.position.push_back(target.position);
    command.kp.push_back(target.kp);
    command.kd.push_back(target.kd);
  }
  ros::Publisher pub = nh.advertise<behavior_msgs::JointCommand>("joint_commands", 1, true);
  command.header.stamp = ros::Time::now();
  pub.publish(command);
  ROS_INFO("joint_hold: holding %zu joints at the home pose", command.name.size());
  ros::spin();
  return 0;
}
