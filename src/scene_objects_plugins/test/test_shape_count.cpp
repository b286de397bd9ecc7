// Counting cloud points inside a posed sphere, capsule or box: the pixel-bounded count equals a
// brute-force count over every point for shapes anywhere in view, partly out of it or behind the
// camera; the mean color is that of the points inside; rgbToHsv matches OpenCV's scale.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "scene_objects_plugins/shape_count.h"

using namespace scene_objects_plugins;

namespace {
const PinholeIntrinsics kCamera{112.0, 112.0, 159.5, 89.5};  // 320x180, 110 deg

// A wall 2 m ahead with a box-shaped bump in the middle, as the camera would see it, with noise
// along each ray; colors: red on the bump, grey elsewhere.
struct Scene {
  OrganizedCloud cloud;
  std::vector<std::uint8_t> colors;
};

Scene scene(unsigned seed = 4) {
  Scene s;
  s.cloud.width = 320;
  s.cloud.height = 180;
  std::mt19937 random(seed);
  std::normal_distribution<double> noise(0.0, 0.01);
  for (int v = 0; v < 180; ++v) {
    for (int u = 0; u < 320; ++u) {
      const bool bump = std::abs(u - 160) < 30 && std::abs(v - 90) < 20;
      const bool hole = (u * 7 + v * 3) % 23 == 0;  // no stereo match: NaN, or infinitely far
      const double z = (bump ? 1.5 : 2.0) + noise(random);
      s.cloud.points.push_back(
          hole ? Eigen::Vector3f::Constant(u % 2 == 0 ? std::nanf("") : INFINITY)
               : Eigen::Vector3f((u - kCamera.cx) / kCamera.fx * z, (v - kCamera.cy) / kCamera.fy * z, z));
      for (int c = 0; c < 3; ++c) s.colors.push_back(bump ? (c == 0 ? 200 : 20) : 128);
    }
  }
  return s;
}

std::size_t bruteForce(const OrganizedCloud& cloud, const CountShape& shape) {
  std::size_t n = 0;
  const Eigen::Isometry3d to_shape = shape.pose.inverse();
  for (const auto& p : cloud.points) {
    if (!p.allFinite()) continue;
    const Eigen::Vector3d q = to_shape * p.cast<double>();
    switch (shape.kind) {
      case CountShape::Kind::Sphere: n += q.norm() <= shape.radius; break;
      case CountShape::Kind::Capsule: {
        const double dz = q.z() - std::clamp(q.z(), -shape.length / 2, shape.length / 2);
        n += std::sqrt(q.x() * q.x() + q.y() * q.y() + dz * dz) <= shape.radius;
        break;
      }
      default: n += (q.cwiseAbs().array() <= (0.5 * shape.size).array()).all(); break;
    }
  }
  return n;
}
}  // namespace

TEST(ShapeCount, BoundedCountEqualsTheBruteForceCount) {
  const Scene s = scene();
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int nonempty = 0;
  for (int i = 0; i < 300; ++i) {
    CountShape shape;
    shape.kind = static_cast<CountShape::Kind>(i % 3);
    shape.pose.translation() = Eigen::Vector3d(1.5 * unit(random), 0.8 * unit(random), 1.8 + 0.5 * unit(random));
    shape.pose.linear() =
        Eigen::AngleAxisd(M_PI * unit(random), Eigen::Vector3d(unit(random), unit(random), 1).normalized())
            .toRotationMatrix();
    shape.radius = 0.05 + 0.2 * std::abs(unit(random));
    shape.length = 0.4 * std::abs(unit(random));
    shape.size = Eigen::Vector3d(0.1 + 0.4 * std::abs(unit(random)), 0.1 + 0.4 * std::abs(unit(random)), 0.5);
    const auto count = countPointsInShape(s.cloud, nullptr, kCamera, shape);
    ASSERT_EQ(count.points, bruteForce(s.cloud, shape)) << "shape " << i;
    EXPECT_LE(count.pixels_visited, 320u * 180u);
    nonempty += count.points > 0;
  }
  EXPECT_GT(nonempty, 100);  // the shapes do hold points
}

TEST(ShapeCount, AShapeReachingBehindTheCameraVisitsEveryPixel) {
  const Scene s = scene();
  CountShape shape;
  shape.kind = CountShape::Kind::Capsule;
  shape.radius = 0.3;
  shape.length = 6.0;  // along the optical axis, from behind the camera to past the wall
  const auto count = countPointsInShape(s.cloud, nullptr, kCamera, shape);
  EXPECT_EQ(count.pixels_visited, 320u * 180u);
  EXPECT_EQ(count.points, bruteForce(s.cloud, shape));
  EXPECT_GT(count.points, 0u);
}

TEST(ShapeCount, MeanColorIsThatOfThePointsInside) {
  const Scene s = scene();
  CountShape shape;
  shape.kind = CountShape::Kind::Box;
  shape.pose.translation() = Eigen::Vector3d(0, 0, 1.5);
  shape.size = Eigen::Vector3d(0.2, 0.2, 0.1);  // on the bump only
  const auto count = countPointsInShape(s.cloud, s.colors.data(), kCamera, shape);
  ASSERT_GT(count.points, 100u);
  EXPECT_NEAR(count.mean_rgb.x(), 200.0, 1e-9);
  EXPECT_NEAR(count.mean_rgb.y(), 20.0, 1e-9);
  // Empty space holds nothing: a box between the camera and the wall.
  shape.pose.translation() = Eigen::Vector3d(0, 0, 0.8);
  EXPECT_EQ(countPointsInShape(s.cloud, s.colors.data(), kCamera, shape).points, 0u);
}

TEST(ShapeCount, RgbToHsvOnOpenCvsScale) {
  const Eigen::Vector3d yellow = rgbToHsv(Eigen::Vector3d(242.25, 216.75, 25.5));  // bullet_sim's yellow
  EXPECT_NEAR(yellow.x(), 26.5, 0.5);
  EXPECT_NEAR(yellow.y(), 228.0, 1.0);
  EXPECT_NEAR(yellow.z(), 242.25, 1e-9);
  EXPECT_NEAR(rgbToHsv(Eigen::Vector3d(25.5, 76.5, 229.5)).x(), 112.5, 0.5);  // blue
  EXPECT_EQ(rgbToHsv(Eigen::Vector3d(100, 100, 100)).y(), 0.0);
  CountShape::Kind kind;
  EXPECT_TRUE(shapeKindFromName("capsule", kind));
  EXPECT_EQ(kind, CountShape::Kind::Capsule);
  EXPECT_FALSE(shapeKindFromName("cone", kind));
}
