// Scene::countPointsInShape: the shape-contains check against the latest image cloud. The shape's
// frame is resolved and the cloud taken under the scene's lock; the count runs without it.
#include <cstdio>

#include "scene_objects_plugins/scene.h"
#include "scene_objects_plugins/shape_count.h"

namespace scene_objects_plugins {

namespace {
Eigen::Isometry3d poseOf(const behavior_core::ShapeQuery& q) {
  constexpr double kDeg = M_PI / 180.0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(q.x, q.y, q.z);
  pose.linear() = (Eigen::AngleAxisd(q.yaw_deg * kDeg, Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(q.pitch_deg * kDeg, Eigen::Vector3d::UnitY()) *
                   Eigen::AngleAxisd(q.roll_deg * kDeg, Eigen::Vector3d::UnitX()))
                      .toRotationMatrix();
  return pose;
}

std::string secondsText(double s) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.1f s", s);
  return text;
}
}  // namespace

std::string Scene::countPointsInShape(const behavior_core::ShapeQuery& query, double now,
                                      behavior_core::ShapeQueryResult& result) const {
  CountShape shape;
  if (!shapeKindFromName(query.shape, shape.kind))
    return "unknown shape '" + query.shape + "' (sphere, capsule or box)";
  shape.radius = query.radius;
  shape.length = query.length;
  shape.size = Eigen::Vector3d(query.size_x, query.size_y, query.size_z);
  std::shared_ptr<const ImageCloud> cloud;
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    cloud = cloud_;
    const std::string error = lookupFrameLocked(query.frame, now, frame);
    if (!error.empty()) return "the shape's frame '" + query.frame + "': " + error;
  }
  if (!cloud || cloud->organized.points.empty()) return "no camera cloud yet";
  if (now - cloud->stamp > query.max_age)
    return "the camera cloud is " + secondsText(now - cloud->stamp) + " old (at most " + secondsText(query.max_age) +
           ")";
  if (cloud->intrinsics.fx <= 0.0) return "no camera intrinsics yet (camera_info)";
  shape.pose = cloud->camera_in_world.inverse() * frame * poseOf(query);
  const auto& organized = cloud->organized;
  const bool colors = organized.rgb.size() == 3 * organized.points.size();
  const ShapeCount count = scene_objects_plugins::countPointsInShape(organized, colors ? organized.rgb.data() : nullptr,
                                                                     cloud->intrinsics, shape);
  result = {};
  result.points = count.points;
  result.stamp = cloud->stamp;
  result.has_color = colors && count.points > 0;
  if (result.has_color) {
    const Eigen::Vector3d hsv = rgbToHsv(count.mean_rgb);
    result.hue = hsv.x(), result.saturation = hsv.y(), result.value = hsv.z();
  }
  return "";
}

}  // namespace scene_objects_plugins
