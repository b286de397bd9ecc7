#pragma once
// One camera image into the scene, as perception does it on its own thread: the cloud decoded, in
// world once per image (for the objects that read points), each detection's mask points and
// robust centroid to world, then the scene's persistent detections and objects updated. The ROS
// provider calls it for every detector's array once tf2 places the image; the scene benchmark
// times it. Message types only, no ros/ros.h.

#include <cstddef>
#include <string>

#include <Eigen/Geometry>

#include <behavior_msgs/DetectionArray.h>
#include <sensor_msgs/PointCloud2.h>

#include "scene_objects_plugins/scene.h"

namespace scene_objects_plugins {

struct SceneImageInput {
  const behavior_msgs::DetectionArray* detections = nullptr;
  const sensor_msgs::PointCloud2* cloud = nullptr;                    // organized, the detections' image
  Eigen::Isometry3d camera_in_world = Eigen::Isometry3d::Identity();  // the cloud's frame
  PinholeIntrinsics intrinsics;                                       // fx 0: unknown
  bool new_cloud = true;  // false when another detector's array of this image handed the cloud over
  std::size_t min_mask_points = 5;
  double now = 0.0;
};

struct SceneImageResult {
  std::string cloud_error;     // why the cloud was unusable ("" when it was used)
  std::size_t detections = 0;  // handed to the scene with a centroid
  std::size_t without_centroid = 0;
  std::string first_reason;  // of the first detection without a centroid
};

SceneImageResult updateSceneFromImage(Scene& scene, const SceneImageInput& input);

}  // namespace scene_objects_plugins
