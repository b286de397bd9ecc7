// Head camera pipeline without ROS: rasterized geometry, stereo noise, detections.
#include "bullet_sim/depth_noise.h"
#include "bullet_sim/detector.h"
#include "bullet_sim/rasterizer.h"
#include "test_helpers.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace bullet_sim;

namespace {
// An optical frame at `position` looking along world +x, tilted down by `pitch` (rad).
Eigen::Isometry3d lookingForward(const Eigen::Vector3d& position, double pitch = 0.0) {
  Eigen::Matrix3d optical_in_body;  // columns: optical x (right), y (down), z (forward) in a x-forward body
  optical_in_body << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()).toRotationMatrix() * optical_in_body;
  pose.translation() = position;
  return pose;
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(p * (v.size() - 1))];
}

bool project(const PinholeModel& m, const Eigen::Isometry3d& camera, const Eigen::Vector3d& world, double& u,
             double& v) {
  const Eigen::Vector3d p = camera.inverse() * world;
  u = m.fx * p.x() / p.z() + m.cx;
  v = m.fy * p.y() / p.z() + m.cy;
  return p.z() > 0;
}

int instanceOf(const PhysicsWorld& sim, const std::string& object, const std::string& part = "") {
  for (const auto& info : sim.instances())
    if (info.object == object && info.part == part) return info.id;
  return -1;
}

const DetectorConfig kExactDetector{12, 0.85, 0.0, 0.0, 0.0};
}  // namespace

TEST(Camera, TessellatedShapesFaceOutward) {
  std::vector<Eigen::Vector3d> positions;
  std::vector<std::array<int, 3>> triangles;
  for (const Shape& shape :
       {Shape::box(1, 2, 3), Shape::sphere(0.5), Shape::cylinder(0.3, 1.0), Shape::capsule(0.2, 0.5)}) {
    tessellate(shape, positions, triangles);
    ASSERT_FALSE(triangles.empty());
    for (const auto& t : triangles) {
      const Eigen::Vector3d n = (positions[t[1]] - positions[t[0]]).cross(positions[t[2]] - positions[t[0]]);
      const Eigen::Vector3d centroid = (positions[t[0]] + positions[t[1]] + positions[t[2]]) / 3.0;
      EXPECT_GE(n.dot(centroid), -1e-12);
    }
  }
}

TEST(Camera, PointCloudOfABoxAtOneMeterMatchesItsGeometryWithinOneCentimeter) {
  WorldDescription world;
  world.objects.push_back(
      parseObjectYaml("{name: crate, type: box, mass: 0, size: {x: 0.4, y: 0.4, z: 0.4}, "
                      "pose: {x: 1.2, y: 0.0, z: 0.6}}"));
  PhysicsWorld sim(world, RobotConfig{});
  // Full resolution: at 320x180 one pixel spans 9 mm at 1 m, as large as the tolerance itself.
  CameraConfig config;
  config.width = 1280;
  config.height = 720;
  Rasterizer rasterizer(config.model());
  const Eigen::Isometry3d camera = lookingForward({0.0, 0.0, 0.6});
  std::vector<RenderItem> items;
  sim.collectRenderItems(items);
  RenderedImage image;
  rasterizer.render(items, camera, image);
  SeededRandom random(3);
  StereoDepthNoise(config).apply(image.depth, image.width, image.height, random);

  const int crate = instanceOf(sim, "crate");
  std::vector<double> xs, ys, zs;
  const PinholeModel& m = rasterizer.model();
  for (int v = 0; v < m.height; ++v)
    for (int u = 0; u < m.width; ++u) {
      const int i = v * m.width + u;
      if (image.instance[i] != crate || !std::isfinite(image.depth[i])) continue;
      const Eigen::Vector3d p = camera * m.backProject(u, v, image.depth[i]);
      xs.push_back(p.x());
      ys.push_back(p.y());
      zs.push_back(p.z());
    }
  ASSERT_GT(xs.size(), 20000u);                  // 0.4 m at 1 m with f = 448 px: ~180 x 180 px
  EXPECT_NEAR(percentile(xs, 0.5), 1.0, 0.01);   // front face plane
  EXPECT_NEAR(percentile(xs, 0.9), 1.0, 0.015);  // noise ~7 mm at 1 m
  EXPECT_NEAR(percentile(ys, 0.0), -0.2, 0.01);
  EXPECT_NEAR(percentile(ys, 1.0), 0.2, 0.01);
  EXPECT_NEAR(percentile(zs, 0.0), 0.4, 0.01);
  EXPECT_NEAR(percentile(zs, 1.0), 0.8, 0.01);
  // Only the front face is visible from straight ahead, and its silhouette edges have no depth.
  EXPECT_LT(percentile(xs, 1.0), 1.05);
  EXPECT_TRUE(std::isnan(image.depth[(m.height / 2) * m.width + m.width / 2 + 0]) ||
              image.instance[(m.height / 2) * m.width + m.width / 2] == crate);
}

TEST(Camera, DepthNoiseGrowsWithRangeSquared) {
  CameraConfig config;
  StereoDepthNoise noise(config);
  EXPECT_NEAR(noise.sigmaAt(2.0) / noise.sigmaAt(1.0), 4.0, 1e-9);
  EXPECT_GT(noise.sigmaAt(1.0), 0.002);
  EXPECT_LT(noise.sigmaAt(1.0), 0.01);
  // A flat wall at 3 m: the measured spread matches sigma.
  std::vector<float> depth(100 * 100, 3.0f);
  SeededRandom random(9);
  noise.apply(depth, 100, 100, random);
  double sum = 0, sq = 0;
  for (float z : depth) sum += z, sq += z * z;
  const double mean = sum / depth.size(), sd = std::sqrt(sq / depth.size() - mean * mean);
  EXPECT_NEAR(mean, 3.0, 0.002);
  EXPECT_NEAR(sd, noise.sigmaAt(3.0), 0.15 * noise.sigmaAt(3.0));
}

TEST(Camera, LeverInViewIsDetectedWhereItIsAndAnOccludedOneIsNot) {
  PhysicsWorld sim(test::world("door_right_pull"), RobotConfig{});
  CameraConfig config;
  Rasterizer rasterizer(config.model());
  // Head height, 1.1 m in front of the door, looking slightly down at the lever (1 m up, y 0.38).
  const Eigen::Isometry3d camera = lookingForward({-1.1, 0.2, 1.55}, 0.35);
  std::vector<RenderItem> items;
  sim.collectRenderItems(items);
  RenderedImage image;
  rasterizer.render(items, camera, image);
  SeededRandom random(1);
  const auto detections = detect(image, sim.instances(), kExactDetector, random);
  const Detection2D* lever = nullptr;
  const Detection2D* panel = nullptr;
  for (const auto& d : detections) {
    if (d.class_name == "door_lever") lever = &d;
    if (d.class_name == "door_panel") panel = &d;
  }
  ASSERT_NE(lever, nullptr);
  ASSERT_NE(panel, nullptr);
  double u, v;
  ASSERT_TRUE(project(rasterizer.model(), camera, {-0.125, 0.32, 1.0}, u, v));  // middle of the near handle
  EXPECT_GE(u, lever->x - 1);
  EXPECT_LE(u, lever->x + lever->width + 1);
  EXPECT_GE(v, lever->y - 1);
  EXPECT_LE(v, lever->y + lever->height + 1);
  EXPECT_LT(lever->width * lever->height, panel->width * panel->height / 20);
  const int lever_pixels = static_cast<int>(std::count(lever->mask.begin(), lever->mask.end(), 255));
  EXPECT_GT(lever_pixels, 12);

  // A box between camera and lever hides it; the panel is still seen around the box.
  std::string error;
  ASSERT_TRUE(sim.addObject(parseObjectYaml("{name: occluder, type: box, mass: 0, size: {x: 0.05, y: 0.3, z: 0.3}, "
                                            "pose: {x: -0.6, y: 0.28, z: 1.25}}"),
                            &error))
      << error;
  items.clear();
  sim.collectRenderItems(items);
  rasterizer.render(items, camera, image);
  bool lever_seen = false, panel_seen = false;
  for (const auto& d : detect(image, sim.instances(), kExactDetector, random)) {
    lever_seen |= d.class_name == "door_lever";
    panel_seen |= d.class_name == "door_panel";
  }
  EXPECT_FALSE(lever_seen);
  EXPECT_TRUE(panel_seen);
}

TEST(Camera, DetectorNoiseIsSeededAndProducesMissesAndFalsePositives) {
  PhysicsWorld sim(test::world("table_balls"), RobotConfig{});
  CameraConfig config;
  Rasterizer rasterizer(config.model());
  const Eigen::Isometry3d camera = lookingForward({0.0, 0.0, 1.5}, 0.7);
  std::vector<RenderItem> items;
  sim.collectRenderItems(items);
  RenderedImage image;
  rasterizer.render(items, camera, image);
  DetectorConfig noisy;
  noisy.miss_probability = 0.2;
  noisy.false_positive_rate = 0.5;
  auto run = [&](uint32_t seed) {
    SeededRandom random(seed);
    std::vector<std::vector<Detection2D>> frames;
    for (int i = 0; i < 50; ++i) frames.push_back(detect(image, sim.instances(), noisy, random));
    return frames;
  };
  const auto a = run(5), b = run(5);
  size_t total = 0, min_count = 1000, max_count = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].size(), b[i].size());
    for (size_t j = 0; j < a[i].size(); ++j) EXPECT_EQ(a[i][j].confidence, b[i][j].confidence);
    total += a[i].size();
    min_count = std::min(min_count, a[i].size());
    max_count = std::max(max_count, a[i].size());
  }
  EXPECT_GT(total, 50u * 5);        // balls, table and bins are in view
  EXPECT_LT(min_count, max_count);  // misses and false positives vary the count
}
