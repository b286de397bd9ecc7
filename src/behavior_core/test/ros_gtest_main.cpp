// main() for rostest gtests: ROS is initialized before any test makes a node handle.
#include <gtest/gtest.h>

#include <ros/ros.h>

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "behavior_core_rostest", ros::init_options::AnonymousName);
  ros::NodeHandle keep_alive;  // the node stays up between tests
  return RUN_ALL_TESTS();
}
