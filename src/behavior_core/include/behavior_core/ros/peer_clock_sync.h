#pragma once
// 5 Hz ping/reply with every peer on one topic, feeding a clock-offset estimator per peer.

#include <cstdint>
#include <map>
#include <string>

#include <ros/ros.h>

#include <behavior_msgs/ClockPing.h>

#include "behavior_core/sync/clock_offset_estimator.h"

namespace behavior_core {

class PeerClockSync {
 public:
  PeerClockSync(ros::NodeHandle& node_handle, const std::string& topic, std::uint64_t my_id, double rate_hz = 5.0);
  // The peer's clock minus ours; 0 until a round trip completed.
  double offset(std::uint64_t peer) const;
  bool knows(std::uint64_t peer) const { return estimators_.count(peer) > 0; }

 private:
  void onMessage(const behavior_msgs::ClockPing& message);
  void ping(const ros::WallTimerEvent&);

  std::uint64_t my_id_;
  ros::Publisher publisher_;
  ros::Subscriber subscriber_;
  ros::WallTimer timer_;
  std::map<std::uint64_t, sync::ClockOffsetEstimator> estimators_;
};

// A random id for a writer or an executor instance.
std::uint64_t randomId();

}  // namespace behavior_core
