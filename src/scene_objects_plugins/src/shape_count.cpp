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

struct PixelRect {
  int u0, v0, u1, v1;  // inclusive
};

struct ShapeTest {
  float m[12];  // cloud frame -> the shape's frame, row-major 3x4
  float r2, half_length;
  Eigen::Vector3f half;

  ShapeTest(const CountShape& shape)
      : r2(static_cast<float>(shape.radius * shape.radius)),
        half_length(static_cast<float>(0.5 * shape.length)),
        half((0.5 * shape.size).cast<float>()) {
    const Eigen::Isometry3d to_shape = shape.pose.inverse();
    for (int row = 0; row < 3; ++row) {
      for (int col = 0; col < 3; ++col) m[4 * row + col] = static_cast<float>(to_shape.linear()(row, col));
      m[4 * row + 3] = static_cast<float>(to_shape.translation()(row));
    }
  }

  // Whether the point at xyz (three floats) is inside. No finiteness test: a NaN or infinite
  // coordinate makes a NaN or infinite q, which fails every comparison of the containment rule.
  template <CountShape::Kind kind>
  inline __attribute__((always_inline)) bool contains(const float* xyz) const {
    const float x = xyz[0], y = xyz[1], z = xyz[2];
    const Eigen::Vector3f q(m[0] * x + m[1] * y + m[2] * z + m[3], m[4] * x + m[5] * y + m[6] * z + m[7],
                            m[8] * x + m[9] * y + m[10] * z + m[11]);
    return insideShape<float>(kind, q, r2, half_length, half);
  }
};

// Points inside among the rectangle's; one loop per kind without branches in it, so that the
// compiler turns it into vector code (8 points at a time where the CPU has AVX2: the clone below).
template <CountShape::Kind kind>
inline __attribute__((always_inline)) std::size_t countInRect(const OrganizedCloud& cloud, const PixelRect& rect,
                                                              const ShapeTest& test) {
  std::size_t inside = 0;
  const std::size_t span = std::size_t(rect.u1 - rect.u0 + 1);
  for (int v = rect.v0; v <= rect.v1; ++v) {
    const float* xyz = cloud.points[std::size_t(v) * cloud.width + rect.u0].data();
    std::uint32_t row_inside = 0;
    for (std::size_t i = 0; i < span; ++i) row_inside += test.contains<kind>(xyz + 3 * i) ? 1u : 0u;
    inside += row_inside;
  }
  return inside;
}

// With colors: the points inside and their colors summed (only for the HSV bounds; branching).
template <CountShape::Kind kind>
std::size_t countAndSumColors(const OrganizedCloud& cloud, const std::uint8_t* colors, const PixelRect& rect,
                              const ShapeTest& test, Eigen::Vector3d& rgb_sum) {
  std::size_t inside = 0;
  std::uint64_t r = 0, g = 0, b = 0;
  for (int v = rect.v0; v <= rect.v1; ++v) {
    for (int u = rect.u0; u <= rect.u1; ++u) {
      const std::size_t index = std::size_t(v) * cloud.width + u;
      if (!test.contains<kind>(cloud.points[index].data())) continue;
      ++inside;
      const std::uint8_t* c = colors + 3 * index;
      r += c[0], g += c[1], b += c[2];
    }
  }
  rgb_sum = Eigen::Vector3d(double(r), double(g), double(b));
  return inside;
}

// The hot loop, compiled twice where GCC can (x86-64 with AVX2 and FMA, and the baseline); the
// loader picks the clone the CPU runs. Eigen::Vector3f is three packed floats, so a row of the
// cloud is one float array.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define SHAPE_COUNT_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define SHAPE_COUNT_CLONES
#endif
static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float), "a cloud row must be one float array");

SHAPE_COUNT_CLONES std::size_t countPoints(const OrganizedCloud& cloud, const PixelRect& rect, const ShapeTest& test,
                                           CountShape::Kind kind) {
  switch (kind) {
    case CountShape::Kind::Sphere: return countInRect<CountShape::Kind::Sphere>(cloud, rect, test);
    case CountShape::Kind::Capsule: return countInRect<CountShape::Kind::Capsule>(cloud, rect, test);
    default: return countInRect<CountShape::Kind::Box>(cloud, rect, test);
  }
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
  const ShapeTest test(shape);
  const PixelRect rect{u0, v0, u1, v1};
  if (colors == nullptr) {
    count.points = countPoints(cloud, rect, test, shape.kind);
  } else {
    Eigen::Vector3d rgb_sum;
    switch (shape.kind) {
      case CountShape::Kind::Sphere:
        count.points = countAndSumColors<CountShape::Kind::Sphere>(cloud, colors, rect, test, rgb_sum);
        break;
      case CountShape::Kind::Capsule:
        count.points = countAndSumColors<CountShape::Kind::Capsule>(cloud, colors, rect, test, rgb_sum);
        break;
      default: count.points = countAndSumColors<CountShape::Kind::Box>(cloud, colors, rect, test, rgb_sum); break;
    }
    if (count.points > 0) count.mean_rgb = rgb_sum / double(count.points);
  }
  count.pixels_visited = std::size_t(u1 - u0 + 1) * std::size_t(v1 - v0 + 1);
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
