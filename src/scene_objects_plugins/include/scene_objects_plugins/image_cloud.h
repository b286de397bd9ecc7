#pragma once
// One camera image's depth as the scene hands it to what reads points: in the world frame (finite
// points only: ApproachTable) and as the organized cloud in the camera's optical frame with its
// colors and intrinsics (the shape-contains count, which bounds a shape to the pixels it covers).
// Shared immutable: perception builds it on its thread and the scene swaps a pointer.
#include <vector>

#include <Eigen/Geometry>

#include "scene_objects_plugins/shape_count.h"

namespace scene_objects_plugins {

struct ImageCloud {
  double stamp = 0.0;                                   // of the image
  Eigen::Vector3d viewpoint = Eigen::Vector3d::Zero();  // the camera's optical center, world
  std::vector<Eigen::Vector3f> points;                  // world, finite
  // The same image in the camera's optical frame, organized, with rgb when the cloud had it.
  OrganizedCloud organized;
  Eigen::Isometry3d camera_in_world = Eigen::Isometry3d::Identity();
  PinholeIntrinsics intrinsics;  // fx 0: unknown (no camera_info yet)
};

}  // namespace scene_objects_plugins
