#include "humanoid_wbc/motion_interpolation.h"

#include <algorithm>

namespace humanoid_wbc {

double minimumJerk(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
}

Eigen::Isometry3d interpolatePose(const Eigen::Isometry3d& from, const Eigen::Isometry3d& to, double s) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translation() = from.translation() + s * (to.translation() - from.translation());
  const Eigen::Quaterniond a(from.linear()), b(to.linear());
  out.linear() = a.slerp(s, b).toRotationMatrix();
  return out;
}

PoseTrajectory::PoseTrajectory(const Eigen::Isometry3d& start, const std::vector<Eigen::Isometry3d>& poses,
                               const std::vector<double>& times) {
  poses_.push_back(start);
  times_.push_back(0.0);
  for (size_t i = 0; i < poses.size(); ++i) {
    poses_.push_back(poses[i]);
    times_.push_back(std::max(times[i], times_.back()));
  }
}

Eigen::Isometry3d PoseTrajectory::at(double t) const {
  if (t <= 0) return poses_.front();
  for (size_t i = 1; i < times_.size(); ++i) {
    if (t < times_[i]) {
      const double span = times_[i] - times_[i - 1];
      const double s = span > 0 ? minimumJerk((t - times_[i - 1]) / span) : 1.0;
      return interpolatePose(poses_[i - 1], poses_[i], s);
    }
  }
  return poses_.back();
}

}  // namespace humanoid_wbc
