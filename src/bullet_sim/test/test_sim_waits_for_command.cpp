// The sim node with ~wait_for_command and no controller (rostest): physics and /clock stand still at
// time 0 while the joint states keep coming, the base pose of that instant is sent once (a repeat
// makes every tf listener warn), and the first joint command starts time.
#include <behavior_msgs/JointCommand.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/JointState.h>
#include <tf2_msgs/TFMessage.h>

#include <atomic>
#include <mutex>

#include "ros_wait.h"

using bullet_sim::test::waitFor;

TEST(SimWaitsForCommand, HoldsTimeSendsTheBasePoseOnceAndStartsAtTheFirstCommand) {
  ros::NodeHandle nh;
  std::mutex mutex;
  sensor_msgs::JointState::ConstPtr joints;
  std::atomic<int> joint_states{0}, base_poses_at_zero{0};
  std::atomic<double> clock{-1.0};
  auto joint_sub = nh.subscribe<sensor_msgs::JointState>("/joint_states", 10, [&](const auto& msg) {
    std::lock_guard<std::mutex> lock(mutex);
    joints = msg;
    ++joint_states;
  });
  auto clock_sub =
      nh.subscribe<rosgraph_msgs::Clock>("/clock", 10, [&](const auto& msg) { clock = msg->clock.toSec(); });
  auto tf_sub = nh.subscribe<tf2_msgs::TFMessage>("/tf", 100, [&](const auto& msg) {
    for (const auto& transform : msg->transforms)
      if (transform.child_frame_id == "pelvis" && transform.header.stamp.isZero()) ++base_poses_at_zero;
  });
  ASSERT_TRUE(waitFor([&] { return joint_states >= 10; }, 30.0)) << "no joint states while waiting";
  // 2 s of waiting: about 100 joint states at 50 Hz.
  const int before = joint_states;
  ASSERT_TRUE(waitFor([&] { return joint_states >= before + 100; }, 20.0));
  EXPECT_EQ(clock, 0.0) << "time ran without a command";
  {
    std::lock_guard<std::mutex> lock(mutex);
    EXPECT_TRUE(joints->header.stamp.isZero());
  }
  EXPECT_LE(base_poses_at_zero, 1) << "the base pose of time 0 was sent again and again";

  // The first command (the state it answers, held) starts physics.
  auto command_pub = nh.advertise<behavior_msgs::JointCommand>("/joint_commands", 10);
  ASSERT_TRUE(waitFor([&] { return command_pub.getNumSubscribers() > 0; }, 20.0));
  behavior_msgs::JointCommand command;
  {
    std::lock_guard<std::mutex> lock(mutex);
    command.name = joints->name;
    command.position = joints->position;
  }
  command.velocity.assign(command.name.size(), 0.0);
  command.effort.assign(command.name.size(), 0.0);
  command.kp.assign(command.name.size(), 0.0);
  command.kd.assign(command.name.size(), 0.0);
  command_pub.publish(command);
  EXPECT_TRUE(waitFor([&] { return clock > 0.1; }, 20.0)) << "time did not start at the first command";
}
