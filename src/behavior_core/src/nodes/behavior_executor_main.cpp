#include <ros/ros.h>

#include "behavior_executor.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "behavior_executor");
  ros::NodeHandle node_handle;
  ros::NodeHandle private_handle("~");
  behavior_core::BehaviorExecutorNode executor(node_handle, private_handle);
  ros::spin();
  return 0;
}
