#pragma once
// Estimates a peer's clock offset from ping/reply round trips, assuming symmetric delays: the peer
// replied at the midpoint of the round trip. The sample with the shortest round trip of the recent
// ones wins, since it bounds the asymmetry best.

#include <deque>

namespace behavior_core::sync {

class ClockOffsetEstimator {
 public:
  // All in seconds: when we sent the ping and got the reply (local clock), and the peer's reply stamp.
  void addRoundTrip(double ping_sent_local, double peer_replied, double reply_received_local);
  bool hasEstimate() const { return !samples_.empty(); }
  // peer clock minus local clock; 0 before the first sample.
  double offset() const;
  double bestRoundTrip() const;
  double toLocal(double peer_time) const { return peer_time - offset(); }

 private:
  struct Sample {
    double offset;
    double round_trip;
  };
  static constexpr std::size_t kWindow = 25;  // 5 s at 5 Hz
  std::deque<Sample> samples_;
};

}  // namespace behavior_core::sync
