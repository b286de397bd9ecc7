#pragma once
// Poses on flat ground: where a sole stands is its x, y, z and yaw; roll and pitch do not count.

#include <Eigen/Geometry>

namespace humanoid_wbc {

// Heading of the pose's x axis about the world's vertical (rad).
double yawOf(const Eigen::Isometry3d& pose);
// x, y, z and yaw of a pose (roll and pitch dropped).
Eigen::Isometry3d flattenedPose(const Eigen::Isometry3d& pose);
// The pose at `position` turned `yaw` about the vertical.
Eigen::Isometry3d floorPose(const Eigen::Vector3d& position, double yaw);

}  // namespace humanoid_wbc
