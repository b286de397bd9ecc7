#include <ros/ros.h>

#include "wbc_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "wbc");
  ros::NodeHandle nh, pnh("~");
  humanoid_wbc::WbcNode node(nh, pnh);
  if (!node.ok()) return 1;
  ros::spin();
  return 0;
}
