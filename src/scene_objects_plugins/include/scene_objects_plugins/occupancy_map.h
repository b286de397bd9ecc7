#pragma once
// Occupancy of the space around the robot from recent camera clouds: an octomap::OcTree in the
// world frame (5 cm voxels by default). Each cloud marks the voxels its rays end in and clears the
// occupied voxels its rays pass through (an occupied voxel in view whose pixel's depth lies farther
// away), so a person who walks away is cleared by the next looks. Free space is not stored: a
// query counts occupied voxels, and unknown space is not occupied. Perception inserts on its
// thread; a tick's query takes the map's lock for the few voxels it reads. No ROS.
#include <cstddef>
#include <memory>
#include <mutex>
#include <vector>

#include <Eigen/Geometry>

#include "scene_objects_plugins/image_cloud.h"
#include "scene_objects_plugins/shape_count.h"

namespace octomap {
class OcTree;
}

namespace scene_objects_plugins {

struct OccupancyParams {
  double resolution = 0.05;      // m, voxel edge
  double max_range = 4.0;        // m: a ray is cast this far at most (the rest of a longer one is not marked)
  int pixel_step = 1;            // every pixel_step-th pixel of every pixel_step-th row marks a voxel
  double clearing_margin = 0.1;  // m: a ray must end this far behind an occupied voxel to clear it
  double keep_radius = 8.0;      // m: voxels farther than this from the camera are dropped (every 20 clouds)
};

struct OccupancyQuery {
  std::size_t occupied = 0;                         // occupied voxels whose centers lie in the shape
  Eigen::Vector3d first = Eigen::Vector3d::Zero();  // one of them (world), when occupied > 0
  double stamp = 0.0;                               // of the newest cloud inserted (0: none yet)
};

struct OccupancyVoxel {
  Eigen::Vector3d center;
  double size;
};

class OccupancyMap {
 public:
  explicit OccupancyMap(OccupancyParams params = {});
  ~OccupancyMap();
  const OccupancyParams& params() const { return params_; }

  // One image's cloud: rays from its viewpoint through the organized points (the camera frame is
  // camera_in_world). Points with no depth (NaN) cast nothing.
  void insert(const ImageCloud& cloud);
  // Occupied voxels whose centers are inside shape, posed in world.
  OccupancyQuery occupiedIn(const CountShape& shape_in_world) const;
  // Every occupied leaf (for rviz), and how many.
  std::vector<OccupancyVoxel> occupiedVoxels() const;
  std::size_t occupiedCount() const;
  void clear();

 private:
  static constexpr unsigned kInsertsPerRoll = 20;
  void dropFarLocked(const Eigen::Vector3d& eye);

  const OccupancyParams params_;
  mutable std::mutex mutex_;
  std::unique_ptr<octomap::OcTree> tree_;
  double stamp_ = 0.0;
  unsigned inserts_ = 0;
};

}  // namespace scene_objects_plugins
