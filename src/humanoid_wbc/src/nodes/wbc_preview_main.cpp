#include <ros/ros.h>

#include "wbc_preview_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "wbc_preview");
  ros::NodeHandle nh, pnh("~");
  humanoid_wbc::WbcPreviewNode node(nh, pnh);
  if (!node.ok()) return 1;
  ros::spin();
  return 0;
}
