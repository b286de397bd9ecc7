#pragma once
// One camera image's depth points in the world frame, finite points only, as the scene hands them
// to the objects that read points (ApproachTable). Shared immutable: perception builds it on its
// thread and the scene swaps a pointer.
#include <vector>

#include <Eigen/Core>

namespace scene_objects_plugins {

struct WorldCloud {
  double stamp = 0.0;                                   // of the image
  Eigen::Vector3d viewpoint = Eigen::Vector3d::Zero();  // the camera's optical center, world
  std::vector<Eigen::Vector3f> points;
};

}  // namespace scene_objects_plugins
