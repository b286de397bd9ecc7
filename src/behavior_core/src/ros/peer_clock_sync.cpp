#include "behavior_core/ros/peer_clock_sync.h"

#include <random>

namespace behavior_core {

std::uint64_t randomId() {
  std::random_device device;
  std::mt19937_64 generator((static_cast<std::uint64_t>(device()) << 32) ^ device() ^
                            static_cast<std::uint64_t>(ros::WallTime::now().toNSec()));
  std::uint64_t id = 0;
  while (id == 0) id = generator();
  return id;
}

PeerClockSync::PeerClockSync(ros::NodeHandle& node_handle, const std::string& topic, std::uint64_t my_id,
                             double rate_hz)
    : my_id_(my_id) {
  publisher_ = node_handle.advertise<behavior_msgs::ClockPing>(topic, 20);
  subscriber_ = node_handle.subscribe(topic, 50, &PeerClockSync::onMessage, this, ros::TransportHints().tcpNoDelay());
  // A wall timer, so pings go on while sim time is paused; stamps are ROS time, as records are.
  timer_ = node_handle.createWallTimer(ros::WallDuration(1.0 / rate_hz), &PeerClockSync::ping, this);
}

double PeerClockSync::offset(std::uint64_t peer) const {
  auto it = estimators_.find(peer);
  return it == estimators_.end() ? 0.0 : it->second.offset();
}

void PeerClockSync::ping(const ros::WallTimerEvent&) {
  behavior_msgs::ClockPing message;
  message.sender_id = my_id_;
  message.ping_sent = ros::Time::now();
  publisher_.publish(message);
}

void PeerClockSync::onMessage(const behavior_msgs::ClockPing& message) {
  if (message.sender_id == my_id_) return;
  if (message.reply_to == 0) {
    behavior_msgs::ClockPing reply;
    reply.sender_id = my_id_;
    reply.reply_to = message.sender_id;
    reply.ping_sent = message.ping_sent;
    reply.replied = ros::Time::now();
    publisher_.publish(reply);
  } else if (message.reply_to == my_id_) {
    estimators_[message.sender_id].addRoundTrip(message.ping_sent.toSec(), message.replied.toSec(),
                                                ros::Time::now().toSec());
  }
}

}  // namespace behavior_core
