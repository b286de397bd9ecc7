#pragma once
// Smooth motions between postures and poses: minimum-jerk timing, pose blending (slerp), and
// waypoint trajectories that pass through every waypoint at its time, at rest.

#include <vector>

#include <Eigen/Dense>
#include <Eigen/Geometry>

namespace humanoid_wbc {

// 0 at s <= 0, 1 at s >= 1, zero velocity and acceleration at both ends.
double minimumJerk(double s);

Eigen::Isometry3d interpolatePose(const Eigen::Isometry3d& from, const Eigen::Isometry3d& to, double s);

class PoseTrajectory {
 public:
  // Starts at `start` (t = 0) and reaches poses[i] at times[i] (increasing, > 0).
  PoseTrajectory(const Eigen::Isometry3d& start, const std::vector<Eigen::Isometry3d>& poses,
                 const std::vector<double>& times);
  Eigen::Isometry3d at(double t) const;
  double duration() const { return times_.back(); }
  const Eigen::Isometry3d& goal() const { return poses_.back(); }

 private:
  std::vector<Eigen::Isometry3d> poses_;  // start first
  std::vector<double> times_;             // 0 first
};

}  // namespace humanoid_wbc
