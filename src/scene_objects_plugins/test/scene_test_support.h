#pragma once
// Feeding a scene as the camera would: the same detections at 10 Hz for a while.
#include <string>
#include <vector>

#include "scene_objects_plugins/scene.h"

namespace scene_test {

inline scene_objects_plugins::RawDetection raw(const std::string& cls, double confidence, double x, double y,
                                               double z = 0.8) {
  return {cls, confidence, Eigen::Vector3d(x, y, z), nullptr};
}

// A camera at the origin, 1.5 m up, looking along world +x (optical z forward, x right, y down).
inline Eigen::Isometry3d cameraLookingAlongX() {
  Eigen::Isometry3d camera = Eigen::Isometry3d::Identity();
  camera.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  camera.translation() = Eigen::Vector3d(0, 0, 1.5);
  return camera;
}

// Batches every 0.1 s over [from, to]; returns the last stamp.
inline double feed(scene_objects_plugins::Scene& scene, double from, double to,
                   const std::vector<scene_objects_plugins::RawDetection>& batch) {
  double t = from;
  for (; t <= to + 1e-9; t += 0.1) scene.addDetections(t, batch, cameraLookingAlongX(), t + 0.08);
  return t - 0.1;
}

}  // namespace scene_test
