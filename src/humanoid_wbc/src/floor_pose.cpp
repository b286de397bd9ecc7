#include "humanoid_wbc/floor_pose.h"

#include <cmath>

namespace humanoid_wbc {

double yawOf(const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d x = pose.linear().col(0);
  return std::atan2(x.y(), x.x());
}

Eigen::Isometry3d floorPose(const Eigen::Vector3d& position, double yaw) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = position;
  pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return pose;
}

Eigen::Isometry3d flattenedPose(const Eigen::Isometry3d& pose) { return floorPose(pose.translation(), yawOf(pose)); }

}  // namespace humanoid_wbc
