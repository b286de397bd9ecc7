// sim: the Bullet simulator node (see README.md for topics, services and parameters).
#include "sim_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "sim");
  ros::NodeHandle nh, pnh("~");
  try {
    bullet_sim::SimNode node(nh, pnh);
    node.run();
  } catch (const std::exception& e) {
    ROS_FATAL("sim: %s", e.what());
    return 1;
  }
  return 0;
}
