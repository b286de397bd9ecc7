#pragma once
// The robot's refusals of this operator's field writes, as they arrive. OperatorReplica hands its
// refusals out only from the blocking waitForApplied(), which a UI thread cannot call; this listens
// to the same executor topic (edit_refusals) and keeps those addressed to one operator id.

#include <cstdint>
#include <functional>
#include <string>

#include <ros/ros.h>

#include <behavior_msgs/EditRefusal.h>

namespace rviz_behavior_panel {

class RefusalListener {
 public:
  using Callback = std::function<void(const behavior_msgs::EditRefusal&)>;
  RefusalListener(ros::NodeHandle& handle, const std::string& executor, std::uint64_t operator_id, Callback callback);

 private:
  std::uint64_t operator_id_;
  std::uint64_t last_sequence_ = 0;
  std::string last_reason_;
  Callback callback_;
  ros::Subscriber subscriber_;
};

}  // namespace rviz_behavior_panel
