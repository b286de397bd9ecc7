#pragma once
// Questions to the ROS master about the graph.

#include <string>

#include <ros/ros.h>

namespace behavior_core {

// Whether the master lists node among the topic's subscribers.
inline bool subscribes(const std::string& node, const std::string& topic) {
  XmlRpc::XmlRpcValue request, response, payload;
  request[0] = ros::this_node::getName();
  if (!ros::master::execute("getSystemState", request, response, payload, false)) return false;
  for (int i = 0; i < payload[1].size(); ++i) {
    if (std::string(payload[1][i][0]) != topic) continue;
    for (int j = 0; j < payload[1][i][1].size(); ++j)
      if (std::string(payload[1][i][1][j]) == node) return true;
  }
  return false;
}

}  // namespace behavior_core
