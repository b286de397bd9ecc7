#pragma once
// Counting the points of an organized cloud inside a shape (sphere, capsule, box) posed in the
// camera's optical frame, and their mean color: the semantic-free check under the paper's reactive
// behaviors (door ajar? something in the hand?). Fast because the shape is projected once to the
// pixel rectangle it can cover (a point inside the shape lies on the ray of its own pixel, whatever
// the stereo noise did to its depth), and only that rectangle is visited. No ROS.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "scene_objects_plugins/mask_points.h"

namespace scene_objects_plugins {

struct PinholeIntrinsics {
  double fx = 0.0, fy = 0.0, cx = 0.0, cy = 0.0;  // pixels, as in sensor_msgs/CameraInfo's K
};

struct CountShape {
  enum class Kind { Sphere, Capsule, Box };
  Kind kind = Kind::Sphere;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // in the cloud's (optical) frame
  double radius = 0.1;                                     // sphere, capsule
  double length = 0.0;                                     // capsule: its segment along the pose's z
  Eigen::Vector3d size = Eigen::Vector3d::Constant(0.2);   // box: full extents along the pose's axes
};

// "sphere" | "capsule" | "box" -> kind; false for another name.
bool shapeKindFromName(const std::string& name, CountShape::Kind& kind);

// Half the extents of the shape's bounding box, in its own frame.
Eigen::Vector3d shapeHalfExtents(const CountShape& shape);

// The one containment rule (the count's hot loop and the occupancy query): whether q, a point in
// the shape's own frame, is inside. r2 is the radius squared, half the box's half extents.
template <typename Scalar>
inline bool insideShape(CountShape::Kind kind, const Eigen::Matrix<Scalar, 3, 1>& q, Scalar r2, Scalar half_length,
                        const Eigen::Matrix<Scalar, 3, 1>& half) {
  if (kind == CountShape::Kind::Sphere) return q.squaredNorm() <= r2;
  if (kind == CountShape::Kind::Capsule) {
    const Scalar dz = q.z() - std::clamp(q.z(), -half_length, half_length);
    return q.x() * q.x() + q.y() * q.y() + dz * dz <= r2;
  }
  // & rather than &&: no branch, so the count's loop can be vector code.
  return (std::abs(q.x()) <= half.x()) & (std::abs(q.y()) <= half.y()) & (std::abs(q.z()) <= half.z());
}

struct ShapeCount {
  std::size_t points = 0;
  Eigen::Vector3d mean_rgb = Eigen::Vector3d::Zero();  // 0..255, when colors were given and points > 0
  std::size_t pixels_visited = 0;                      // the rectangle's area, for the benchmark
};

// Points of cloud inside shape. colors: nullptr, or rgb8 of the same size (3 bytes per pixel,
// row-major). A shape reaching behind the camera bounds nothing, so every pixel is visited.
ShapeCount countPointsInShape(const OrganizedCloud& cloud, const std::uint8_t* colors, const PinholeIntrinsics& camera,
                              const CountShape& shape);

// OpenCV's HSV scale (hue 0..179, saturation and value 0..255) of an rgb color, as the color
// detector's ranges are written.
Eigen::Vector3d rgbToHsv(const Eigen::Vector3d& rgb);

}  // namespace scene_objects_plugins
