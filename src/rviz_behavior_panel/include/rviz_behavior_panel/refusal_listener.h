#pragma once
// The robot's refusals of this operator's field writes, as they arrive. OperatorReplica hands its
// refusals out only from the blocking waitForApplied(), which a UI thread cannot call; this listens
// to the same executor topic (edit_refusals) and keeps those addressed to one operator id.
//
// The replica resends a write until a snapshot acknowledges the message that last carried it. A
// resend that reaches the robot after the robot applied the first send and then changed the value
// itself (it clears resetFailures and manualStepRequested, advances nextExecutionIndex) is refused
// as stale, though the operator's edit was applied. So only a refusal of a write's first send is
// reported; refusals of later resends are dropped.

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <utility>

#include <ros/ros.h>

#include <behavior_msgs/EditRefusal.h>

namespace rviz_behavior_panel {

class RefusalListener {
 public:
  using Callback = std::function<void(const behavior_msgs::EditRefusal&)>;
  RefusalListener(ros::NodeHandle& handle, const std::string& executor, std::uint64_t operator_id, Callback callback);

  // A write of field on node_id (0: a root field) was first sent in edits message sequence.
  void sent(std::uint32_t node_id, const std::string& field, std::uint64_t sequence);

 private:
  void onRefusal(const behavior_msgs::EditRefusal& refusal);

  std::uint64_t operator_id_;
  Callback callback_;
  std::map<std::pair<std::uint32_t, std::string>, std::uint64_t> first_send_;
  ros::Subscriber subscriber_;
};

}  // namespace rviz_behavior_panel
