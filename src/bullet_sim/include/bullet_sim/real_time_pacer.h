// Keeps simulated time at most `factor` times faster than wall time (0 = as fast as possible),
// and measures the factor actually achieved.
#pragma once

#include <algorithm>

namespace bullet_sim {
class RealTimePacer {
 public:
  explicit RealTimePacer(double factor) : factor_(std::max(0.0, factor)) {}

  // Wall seconds to wait before simulating on, given the time elapsed on both clocks since start.
  double waitSeconds(double sim_elapsed, double wall_elapsed) const {
    if (factor_ <= 0.0) return 0.0;
    return std::max(0.0, sim_elapsed / factor_ - wall_elapsed);
  }

  static double achieved(double sim_elapsed, double wall_elapsed) {
    return wall_elapsed > 0.0 ? sim_elapsed / wall_elapsed : 0.0;
  }

  double factor() const { return factor_; }

 private:
  double factor_;
};
}  // namespace bullet_sim
