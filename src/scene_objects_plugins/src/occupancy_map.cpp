#include "scene_objects_plugins/occupancy_map.h"

#include <algorithm>
#include <cmath>

#include <octomap/OcTree.h>

namespace scene_objects_plugins {

OccupancyMap::OccupancyMap(OccupancyParams params)
    : params_(params), tree_(std::make_unique<octomap::OcTree>(params.resolution)) {}

OccupancyMap::~OccupancyMap() = default;

void OccupancyMap::insert(const ImageCloud& cloud) {
  const OrganizedCloud& organized = cloud.organized;
  if (organized.width == 0 || organized.points.size() != std::size_t(organized.width) * organized.height) return;
  const int step = std::max(1, params_.pixel_step);
  const Eigen::Affine3f to_world = cloud.camera_in_world.cast<float>();
  // Where the rays end: the voxels hit, each once (outside the lock).
  octomap::KeySet hit;
  for (unsigned v = 0; v < organized.height; v += step) {
    for (unsigned u = 0; u < organized.width; u += step) {
      const Eigen::Vector3f& p = organized.points[std::size_t(v) * organized.width + u];
      if (!p.allFinite() || p.z() <= 0.0f || p.z() > params_.max_range) continue;
      const Eigen::Vector3f w = to_world * p;
      octomap::OcTreeKey key;
      if (tree_->coordToKeyChecked(w.x(), w.y(), w.z(), key)) hit.insert(key);
    }
  }
  const Eigen::Vector3d eye = cloud.camera_in_world.translation();
  std::lock_guard<std::mutex> lock(mutex_);
  // What the rays passed through: an occupied voxel in view is seen through when the ray of the
  // pixel it projects to ends farther than it (by more than the margin). Casting every ray voxel by
  // voxel (octomap's computeUpdate) gives the same answer for the occupied voxels and costs 0.2 -
  // 0.5 s per 320x180 cloud in a room; free space is not kept, so unknown counts as not occupied.
  std::vector<octomap::OcTreeKey> seen_through;
  const PinholeIntrinsics& camera = cloud.intrinsics;
  if (camera.fx > 0.0 && camera.fy > 0.0) {
    const Eigen::Isometry3d to_camera = cloud.camera_in_world.inverse();
    const double margin = params_.clearing_margin;
    for (auto it = tree_->begin_leafs(), end = tree_->end_leafs(); it != end; ++it) {
      if (!tree_->isNodeOccupied(*it)) continue;
      const octomap::point3d c = it.getCoordinate();
      const Eigen::Vector3d q = to_camera * Eigen::Vector3d(c.x(), c.y(), c.z());
      if (q.z() <= 0.05 || q.z() > params_.max_range) continue;
      const long u = std::lround(camera.fx * q.x() / q.z() + camera.cx);
      const long v = std::lround(camera.fy * q.y() / q.z() + camera.cy);
      if (u < 0 || v < 0 || u >= long(organized.width) || v >= long(organized.height)) continue;
      const float depth = organized.points[std::size_t(v) * organized.width + u].z();
      if (std::isfinite(depth) && depth > q.z() + margin && !hit.count(it.getKey()))
        seen_through.push_back(it.getKey());
    }
  }
  for (const auto& key : seen_through) tree_->updateNode(key, false, true);
  for (const auto& key : hit) tree_->updateNode(key, true, true);
  tree_->updateInnerOccupancy();
  // Rolling: every so often the voxels far from the camera are dropped, so the map stays the size
  // of the room around the robot.
  if (++inserts_ % kInsertsPerRoll == 0) dropFarLocked(eye);
  stamp_ = cloud.stamp;
}

// octomap's deleteNode leaves emptied child arrays behind (and its node destructor asserts on them),
// so the far voxels are dropped by copying the near ones into a fresh tree; voxels seen through
// until octomap's lower clamp are dropped too. Leaves pruned to coarser sizes are not copied.
void OccupancyMap::dropFarLocked(const Eigen::Vector3d& eye) {
  auto kept = std::make_unique<octomap::OcTree>(params_.resolution);
  const double keep2 = params_.keep_radius * params_.keep_radius;
  const unsigned finest = tree_->getTreeDepth();
  for (auto it = tree_->begin_leafs(), end = tree_->end_leafs(); it != end; ++it) {
    if (it.getDepth() != finest) continue;
    const octomap::point3d c = it.getCoordinate();
    const double dx = c.x() - eye.x(), dy = c.y() - eye.y(), dz = c.z() - eye.z();
    if (dx * dx + dy * dy + dz * dz > keep2 || it->getLogOdds() <= tree_->getClampingThresMinLog()) continue;
    kept->setNodeValue(it.getKey(), it->getLogOdds(), true);
  }
  kept->updateInnerOccupancy();
  tree_ = std::move(kept);
}

OccupancyQuery OccupancyMap::occupiedIn(const CountShape& shape) const {
  OccupancyQuery query;
  // The shape's bounding box in world: its own box's corners through its pose.
  const Eigen::Vector3d half = shapeHalfExtents(shape);
  Eigen::Vector3d low = Eigen::Vector3d::Constant(1e18), high = Eigen::Vector3d::Constant(-1e18);
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0})
      for (double sz : {-1.0, 1.0}) {
        const Eigen::Vector3d corner = shape.pose * Eigen::Vector3d(sx * half.x(), sy * half.y(), sz * half.z());
        low = low.cwiseMin(corner), high = high.cwiseMax(corner);
      }
  const Eigen::Isometry3d to_shape = shape.pose.inverse();
  const double r2 = shape.radius * shape.radius;
  const Eigen::Vector3d box_half = 0.5 * shape.size;
  std::lock_guard<std::mutex> lock(mutex_);
  query.stamp = stamp_;
  const octomap::point3d min(low.x(), low.y(), low.z()), max(high.x(), high.y(), high.z());
  for (auto it = tree_->begin_leafs_bbx(min, max), end = tree_->end_leafs_bbx(); it != end; ++it) {
    if (!tree_->isNodeOccupied(*it)) continue;
    // A coarse (pruned) leaf is looked at by its center, as a fine one.
    const octomap::point3d c = it.getCoordinate();
    const Eigen::Vector3d center(c.x(), c.y(), c.z());
    if (!insideShape<double>(shape.kind, to_shape * center, r2, 0.5 * shape.length, box_half)) continue;
    if (query.occupied++ == 0) query.first = center;
  }
  return query;
}

std::vector<OccupancyVoxel> OccupancyMap::occupiedVoxels() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<OccupancyVoxel> voxels;
  for (auto it = tree_->begin_leafs(), end = tree_->end_leafs(); it != end; ++it) {
    if (!tree_->isNodeOccupied(*it)) continue;
    const octomap::point3d c = it.getCoordinate();
    voxels.push_back({Eigen::Vector3d(c.x(), c.y(), c.z()), it.getSize()});
  }
  return voxels;
}

std::size_t OccupancyMap::occupiedCount() const { return occupiedVoxels().size(); }

void OccupancyMap::clear() {
  std::lock_guard<std::mutex> lock(mutex_);
  tree_->clear();
  stamp_ = 0.0;
}

}  // namespace scene_objects_plugins
