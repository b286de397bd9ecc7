// The shape count's cost on a ZED HD720-sized organized cloud (1280x720 = 921,600 points): a table
// scene 1-3 m away, shapes where a behavior puts them (a 12 cm sphere at a hand, a doorway-sized
// box, a capsule), against PCL's CropBox on the same cloud in the same run (the box; CropBox
// handles boxes only). Prints BENCH lines with the median of the runs.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include <pcl/filters/crop_box.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "scene_objects_plugins/shape_count.h"

using namespace scene_objects_plugins;

namespace {
double medianMs(int runs, const std::function<void()>& work) {
  std::vector<double> ms;
  for (int i = 0; i < runs; ++i) {
    const auto start = std::chrono::steady_clock::now();
    work();
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}
}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::stoi(argv[1]) : 50;
  const int width = 1280, height = 720;
  const PinholeIntrinsics camera{448.0, 448.0, 639.5, 359.5};  // 110 deg horizontal
  OrganizedCloud cloud;
  cloud.width = width;
  cloud.height = height;
  auto pcl_cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const double z = v > height / 2 ? 1.0 + 2.0 * (height - v) / height : 3.0;  // floor/table, then a wall
      const Eigen::Vector3f p((u - camera.cx) / camera.fx * z, (v - camera.cy) / camera.fy * z, z);
      cloud.points.push_back(p);
      pcl_cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
    }
  }
  std::printf("BENCH shape_count_cloud_points value=%zu\n", cloud.points.size());
  auto surfaceAt = [&](int u, int v) { return cloud.points[v * width + u].cast<double>(); };
  CountShape sphere, capsule, box, everything;
  sphere.kind = CountShape::Kind::Sphere;  // at a hand, on the near surface
  sphere.radius = 0.12;
  sphere.pose.translation() = surfaceAt(800, 500);
  capsule.kind = CountShape::Kind::Capsule;  // upright on the wall, as the table search's
  capsule.radius = 0.05;
  capsule.length = 0.75;
  capsule.pose.translation() = surfaceAt(400, 200);
  capsule.pose.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  box.kind = CountShape::Kind::Box;
  box.size = Eigen::Vector3d(0.9, 1.5, 0.6);  // a doorway's volume
  box.pose.translation() = Eigen::Vector3d(0.0, -0.2, 2.8);
  everything.kind = CountShape::Kind::Box;  // the worst case: the shape covers the whole view
  everything.size = Eigen::Vector3d(20.0, 20.0, 5.9);
  everything.pose.translation() = Eigen::Vector3d(0.0, 0.0, 3.0);
  std::size_t n = 0;
  for (const auto& [name, shape] : {std::pair<const char*, CountShape>{"sphere", sphere},
                                    {"capsule", capsule},
                                    {"box", box},
                                    {"box_whole_view", everything}}) {
    const double ms = medianMs(runs, [&] { n = countPointsInShape(cloud, nullptr, camera, shape).points; });
    std::printf("BENCH shape_contains_ms shape=%s points=%zu cloud=1280x720 value=%.3f\n", name, n, ms);
  }
  const double ours = medianMs(runs, [&] { n = countPointsInShape(cloud, nullptr, camera, box).points; });
  pcl::CropBox<pcl::PointXYZ> crop;
  crop.setInputCloud(pcl_cloud);
  const Eigen::Vector3f half = (0.5 * box.size).cast<float>();
  crop.setMin(Eigen::Vector4f(-half.x(), -half.y(), -half.z(), 1.0f));
  crop.setMax(Eigen::Vector4f(half.x(), half.y(), half.z(), 1.0f));
  crop.setTranslation(box.pose.translation().cast<float>());
  crop.setRotation(Eigen::Vector3f::Zero());
  std::vector<int> indices;
  const double pcl_ms = medianMs(runs, [&] { crop.filter(indices); });
  std::printf("BENCH pcl_cropbox_ms shape=box points=%zu cloud=1280x720 value=%.3f\n", indices.size(), pcl_ms);
  std::printf("BENCH shape_contains_speedup_vs_cropbox shape=box value=%.1f\n", pcl_ms / ours);
  return n == indices.size() ? 0 : 1;  // the two must agree on the box
}
