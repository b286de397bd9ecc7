#pragma once
// Whether the robot is down: the measured pelvis too low above the support soles, or its vertical
// axis tilted too far. Pure logic, no ROS: the controller fails what runs when a fall begins.

#include <string>

#include <Eigen/Geometry>

namespace humanoid_wbc {

class FallMonitor {
 public:
  // A fall: the pelvis less than `pelvis_height` (m) above the soles, or tilted past `tilt_deg`.
  FallMonitor(double pelvis_height, double tilt_deg) : pelvis_height_(pelvis_height), tilt_deg_(tilt_deg) {}

  // One tick with the measured pelvis and the height of the support soles (world). True when a
  // fall begins now (the robot was up); the reason then holds until the robot is up again.
  bool update(const Eigen::Isometry3d& base_pose, double sole_z);
  // Empty while the robot is up, else what the pelvis showed when it fell.
  const std::string& reason() const { return reason_; }

 private:
  double pelvis_height_, tilt_deg_;
  std::string reason_;
};

}  // namespace humanoid_wbc
