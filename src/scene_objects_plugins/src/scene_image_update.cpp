#include "scene_objects_plugins/scene_image_update.h"

#include <memory>
#include <vector>

#include "scene_objects_plugins/image_cloud.h"
#include "scene_objects_plugins/mask_points.h"

namespace scene_objects_plugins {

SceneImageResult updateSceneFromImage(Scene& scene, const SceneImageInput& input) {
  SceneImageResult result;
  const double stamp = input.detections->header.stamp.toSec();
  OrganizedCloud cloud;
  result.cloud_error = decodeCloud(*input.cloud, cloud);
  std::vector<RawDetection> raws;
  if (result.cloud_error.empty()) {
    const Eigen::Isometry3f to_world = input.camera_in_world.cast<float>();
    if (input.new_cloud) {
      auto world_cloud = std::make_shared<ImageCloud>();
      world_cloud->stamp = input.cloud->header.stamp.toSec();
      world_cloud->viewpoint = input.camera_in_world.translation();
      world_cloud->points.reserve(cloud.points.size());
      world_cloud->organized = cloud;  // for the shape-contains count, in the camera's frame
      world_cloud->camera_in_world = input.camera_in_world;
      world_cloud->intrinsics = input.intrinsics;
      for (const auto& p : cloud.points)
        if (p.allFinite()) world_cloud->points.push_back(to_world * p);
      scene.setCloud(std::move(world_cloud));
    }
    for (const auto& detection : centroidDetections(*input.detections, cloud, input.min_mask_points)) {
      if (!detection.reason.empty()) {
        if (result.without_centroid++ == 0) result.first_reason = detection.reason;
        continue;
      }
      auto points = std::make_shared<std::vector<Eigen::Vector3f>>();
      points->reserve(detection.mask_points.size());
      for (const auto& p : detection.mask_points) points->push_back(to_world * p);
      raws.push_back({detection.class_name, detection.confidence, input.camera_in_world * detection.centroid, points});
    }
  }
  result.detections = raws.size();
  scene.addDetections(stamp, raws, input.camera_in_world, input.now);
  return result;
}

}  // namespace scene_objects_plugins
