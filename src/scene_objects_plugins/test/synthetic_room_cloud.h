#pragma once
// A camera cloud of a room as the head camera would see it, for the occupancy tests and
// benchmark: the camera of scene_test::cameraLookingAlongX (1.5 m up, looking along world +x), a
// floor, a wall 3.5 m ahead and, optionally, a person (a box 0.4 m deep, 0.5 m wide, 1.8 m tall)
// standing 2 m ahead. Organized 320x180 in the optical frame; rays that hit nothing have no depth.
#include <cmath>
#include <limits>
#include <memory>

#include "scene_objects_plugins/image_cloud.h"
#include "scene_test_support.h"

namespace scene_test {

inline std::shared_ptr<scene_objects_plugins::ImageCloud> roomCloud(double stamp, bool person, unsigned width = 320,
                                                                    unsigned height = 180) {
  const scene_objects_plugins::PinholeIntrinsics camera{0.35 * width, 0.35 * width, 0.5 * (width - 1.0),
                                                        0.5 * (height - 1.0)};
  auto cloud = std::make_shared<scene_objects_plugins::ImageCloud>();
  cloud->stamp = stamp;
  cloud->camera_in_world = cameraLookingAlongX();
  cloud->viewpoint = cloud->camera_in_world.translation();
  cloud->intrinsics = camera;
  auto& organized = cloud->organized;
  organized.width = width;
  organized.height = height;
  const Eigen::Vector3d eye = cloud->camera_in_world.translation();
  const Eigen::Matrix3d rotation = cloud->camera_in_world.linear();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (unsigned v = 0; v < height; ++v)
    for (unsigned u = 0; u < width; ++u) {
      const Eigen::Vector3d ray((u - camera.cx) / camera.fx, (v - camera.cy) / camera.fy, 1.0);  // optical, z = 1
      const Eigen::Vector3d w = rotation * ray;
      double s = std::numeric_limits<double>::infinity();
      if (w.x() > 1e-9) s = (3.5 - eye.x()) / w.x();         // the wall
      if (w.z() < -1e-9) s = std::min(s, -eye.z() / w.z());  // the floor
      if (person && w.x() > 1e-9) {
        const double t = (1.8 - eye.x()) / w.x();  // the person's front face
        const Eigen::Vector3d hit = eye + t * w;
        if (std::abs(hit.y()) <= 0.25 && hit.z() >= 0.0 && hit.z() <= 1.8) s = std::min(s, t);
      }
      if (std::isfinite(s)) {
        organized.points.push_back((s * ray).cast<float>());
        cloud->points.push_back((eye + s * w).cast<float>());
      } else {
        organized.points.emplace_back(nan, nan, nan);
      }
    }
  return cloud;
}

}  // namespace scene_test
