#include "scene_objects_plugins/shape_count.h"

#include <algorithm>
#include <cmath>

namespace scene_objects_plugins {

bool shapeKindFromName(const std::string& name, CountShape::Kind& kind) {
  if (name == "sphere")
    kind = CountShape::Kind::Sphere;
  else if (name == "capsule")
    kind = CountShape::Kind::Capsule;
  else if (name == "box")
    kind = CountShape::Kind::Box;
  else
    return false;
  return true;
}

Eigen::Vector3d shapeHalfExtents(const CountShape& shape) {
  switch (shape.kind) {
    case CountShape::Kind::Sphere: return Eigen::Vector3d::Constant(shape.radius);
    case CountShape::Kind::Capsule:
      return Eigen::Vector3d(shape.radius, shape.radius, shape.radius + 0.5 * shape.length);
    default: return 0.5 * shape.size;
  }
}

namespace {

// The shape's corners of a bounding box in its own frame.
std::vector<Eigen::Vector3d> boundingCorners(const CountShape& shape) {
  const Eigen::Vector3d half = shapeHalfExtents(shape);
  std::vector<Eigen::Vector3d> corners;
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0})
      for (double sz : {-1.0, 1.0}) corners.emplace_back(sx * half.x(), sy * half.y(), sz * half.z());
  return corners;
}

}  // namespace

ShapeCount countPointsInShape(const OrganizedCloud& cloud, const std::uint8_t* colors, const PinholeIntrinsics& camera,
                              const CountShape& shape) {
  ShapeCount count;
  if (cloud.width == 0 || cloud.height == 0 || cloud.points.size() != std::size_t(cloud.width) * cloud.height)
    return count;
  // The pixel rectangle the shape can cover: its bounding box's corners projected.
  int u0 = 0, v0 = 0, u1 = static_cast<int>(cloud.width) - 1, v1 = static_cast<int>(cloud.height) - 1;
  const auto corners = boundingCorners(shape);
  bool in_front = camera.fx > 0.0 && camera.fy > 0.0;
  double umin = 1e18, umax = -1e18, vmin = 1e18, vmax = -1e18;
  for (const auto& corner : corners) {
    const Eigen::Vector3d p = shape.pose * corner;
    if (p.z() <= 1e-3) {
      in_front = false;
      break;
    }
    const double u = camera.fx * p.x() / p.z() + camera.cx, v = camera.fy * p.y() / p.z() + camera.cy;
    umin = std::min(umin, u), umax = std::max(umax, u), vmin = std::min(vmin, v), vmax = std::max(vmax, v);
  }
  if (in_front) {
    u0 = std::max(u0, static_cast<int>(std::floor(umin)));
    v0 = std::max(v0, static_cast<int>(std::floor(vmin)));
    u1 = std::min(u1, static_cast<int>(std::ceil(umax)));
    v1 = std::min(v1, static_cast<int>(std::ceil(vmax)));
  }
  if (u1 < u0 || v1 < v0) return count;
  // Points into the shape's frame: one affine map per point, float for speed.
  const Eigen::Affine3f to_shape = shape.pose.inverse().cast<float>();
  const float r2 = static_cast<float>(shape.radius * shape.radius);
  const float half_length = static_cast<float>(0.5 * shape.length);
  const Eigen::Vector3f half = (0.5 * shape.size).cast<float>();
  const CountShape::Kind kind = shape.kind;
  double r = 0.0, g = 0.0, b = 0.0;
  for (int v = v0; v <= v1; ++v) {
    const std::size_t row = std::size_t(v) * cloud.width;
    for (int u = u0; u <= u1; ++u) {
      const Eigen::Vector3f& p = cloud.points[row + u];
      if (!std::isfinite(p.z())) continue;
      const Eigen::Vector3f q = to_shape * p;
      if (!insideShape<float>(kind, q, r2, half_length, half)) continue;
      ++count.points;
      if (colors != nullptr) {
        const std::uint8_t* c = colors + 3 * (row + u);
        r += c[0], g += c[1], b += c[2];
      }
    }
  }
  count.pixels_visited = std::size_t(u1 - u0 + 1) * std::size_t(v1 - v0 + 1);
  if (colors != nullptr && count.points > 0) count.mean_rgb = Eigen::Vector3d(r, g, b) / double(count.points);
  return count;
}

Eigen::Vector3d rgbToHsv(const Eigen::Vector3d& rgb) {
  const double r = rgb.x() / 255.0, g = rgb.y() / 255.0, b = rgb.z() / 255.0;
  const double max = std::max({r, g, b}), min = std::min({r, g, b}), delta = max - min;
  double hue = 0.0;
  if (delta > 1e-9) {
    if (max == r)
      hue = 60.0 * std::fmod((g - b) / delta + 6.0, 6.0);
    else if (max == g)
      hue = 60.0 * ((b - r) / delta + 2.0);
    else
      hue = 60.0 * ((r - g) / delta + 4.0);
  }
  const double saturation = max > 1e-9 ? delta / max : 0.0;
  return {hue / 2.0, 255.0 * saturation, 255.0 * max};
}

}  // namespace scene_objects_plugins
