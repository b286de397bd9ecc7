#include "humanoid_wbc/fall_monitor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace humanoid_wbc {

bool FallMonitor::update(const Eigen::Isometry3d& base_pose, double sole_z) {
  const double height = base_pose.translation().z() - sole_z;
  const double tilt_deg = std::acos(std::clamp(base_pose.linear()(2, 2), -1.0, 1.0)) * 180.0 / M_PI;
  const bool down = height < pelvis_height_ || tilt_deg > tilt_deg_;
  if (!down) {
    reason_.clear();
    return false;
  }
  if (!reason_.empty()) return false;
  char reason[128];
  std::snprintf(reason, sizeof(reason), "the robot fell (pelvis %.2f m above the soles, tilted %.0f deg)", height,
                tilt_deg);
  reason_ = reason;
  return true;
}

}  // namespace humanoid_wbc
