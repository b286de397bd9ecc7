// The scene's queries of a shape posed in a frame: the camera points in it (the shape-contains
// check, against the latest image cloud) and the occupied voxels in it (the occupancy map). The
// shape's frame is resolved and the cloud or map taken under the scene's lock; the count runs
// without it.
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

std::string Scene::shapeInWorldLocked(const behavior_core::ShapeQuery& query, double now, CountShape& shape) const {
  if (!shapeKindFromName(query.shape, shape.kind))
    return "unknown shape '" + query.shape + "' (sphere, capsule or box)";
  shape.radius = query.radius;
  shape.length = query.length;
  shape.size = Eigen::Vector3d(query.size_x, query.size_y, query.size_z);
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  const std::string error = lookupFrameLocked(query.frame, now, frame);
  if (!error.empty()) return "the shape's frame '" + query.frame + "': " + error;
  shape.pose = frame * poseOf(query);
  return "";
}

std::string Scene::countPointsInShape(const behavior_core::ShapeQuery& query, double now,
                                      behavior_core::ShapeQueryResult& result) const {
  CountShape shape;
  std::shared_ptr<const ImageCloud> cloud;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    cloud = cloud_;
    const std::string error = shapeInWorldLocked(query, now, shape);
    if (!error.empty()) return error;
  }
  if (!cloud || cloud->organized.points.empty()) return "no camera cloud yet";
  if (now - cloud->stamp > query.max_age)
    return "the camera cloud is " + secondsText(now - cloud->stamp) + " old (at most " + secondsText(query.max_age) +
           ")";
  if (cloud->intrinsics.fx <= 0.0) return "no camera intrinsics yet (camera_info)";
  shape.pose = cloud->camera_in_world.inverse() * shape.pose;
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

std::string Scene::countOccupiedInShape(const behavior_core::ShapeQuery& query, double now,
                                        behavior_core::OccupancyQueryResult& result) const {
  CountShape shape;
  std::shared_ptr<const OccupancyMap> map;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    map = occupancy_;
    const std::string error = shapeInWorldLocked(query, now, shape);
    if (!error.empty()) return error;
  }
  if (!map) return "cannot check occupancy: the scene keeps no occupancy map";
  const OccupancyQuery occupied = map->occupiedIn(shape);
  if (occupied.stamp <= 0.0) return "no camera cloud in the occupancy map yet";
  if (now - occupied.stamp > query.max_age)
    return "the occupancy map's newest cloud is " + secondsText(now - occupied.stamp) + " old (at most " +
           secondsText(query.max_age) + ")";
  result = {};
  result.occupied = occupied.occupied;
  result.first_x = occupied.first.x(), result.first_y = occupied.first.y(), result.first_z = occupied.first.z();
  result.stamp = occupied.stamp;
  return "";
}

}  // namespace scene_objects_plugins
