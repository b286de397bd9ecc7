#include "behavior_core/sync/clock_offset_estimator.h"

#include <algorithm>

namespace behavior_core::sync {

void ClockOffsetEstimator::addRoundTrip(double ping_sent_local, double peer_replied, double reply_received_local) {
  double round_trip = reply_received_local - ping_sent_local;
  if (round_trip < 0.0) return;  // a reply to a ping from before a clock jump
  samples_.push_back({peer_replied - 0.5 * (ping_sent_local + reply_received_local), round_trip});
  if (samples_.size() > kWindow) samples_.pop_front();
}

double ClockOffsetEstimator::offset() const {
  if (samples_.empty()) return 0.0;
  auto best = std::min_element(samples_.begin(), samples_.end(),
                               [](const Sample& a, const Sample& b) { return a.round_trip < b.round_trip; });
  return best->offset;
}

double ClockOffsetEstimator::bestRoundTrip() const {
  double best = 0.0;
  for (std::size_t i = 0; i < samples_.size(); ++i)
    if (i == 0 || samples_[i].round_trip < best) best = samples_[i].round_trip;
  return best;
}

}  // namespace behavior_core::sync
