// The behavior scene's per-frame costs on a synthetic door image (no ROS master; the image of
// test/synthetic_door_image.h: a panel and its lever 1.3 m ahead, seen as the door behaviors look
// at the lever).
//   BENCH scene_update_ms resolution=WxH objects=door value=<median>   one image into the scene:
//     cloud decoded and put in world, mask points and centroids, persistent detections, the Door
//     refitted on the new points (scene_image_update.h, as the ROS provider calls it)
//   BENCH door_fit_ms resolution=WxH value=<median>                     setting up a Door (RANSAC)
//   BENCH persistent_detections_update_us detections=50 value=<median>  one batch into the tracker
//   BENCH octomap_insert_ms points=57600 pixel_step=S value=<median>    one 320x180 room cloud
//     (synthetic_room_cloud.h: floor, wall 3.5 m, a person 1.8 m ahead) into the occupancy map
//   BENCH region_clear_query_ms value=<median>                          a doorway-sized box queried
//   BENCH door_hinge_fit_ms frames=16 points=100 value=<median>         the Door's hinge fit (Ceres) at
//     its largest: 16 frames of a panel swinging 2 deg apart, 100 points each, 1 cm noise
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "scene_objects_plugins/hinge_fit.h"
#include "scene_objects_plugins/object_type_registry.h"
#include "scene_objects_plugins/occupancy_map.h"
#include "scene_objects_plugins/scene_image_update.h"
#include "synthetic_door_image.h"
#include "synthetic_room_cloud.h"

namespace {
using namespace scene_objects_plugins;
using Clock = std::chrono::steady_clock;
using scene_test::DoorImage;
using scene_test::doorImage;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

bool benchScene(int width, int height, int runs) {
  DoorImage image = doorImage(width, height);
  Scene scene(builtinObjectTypes());
  double stamp = 100.0;
  for (int i = 0; i < 15; ++i, stamp += 0.1)
    updateSceneFromImage(scene, scene_test::imageInput(image, stamp));  // stable
  const std::string error = scene.setupObject("Door", "door", scene_test::kDoorImageFields, stamp);
  if (!error.empty()) {
    std::fprintf(stderr, "scene_benchmark: %dx%d: %s\n", width, height, error.c_str());
    return false;
  }
  std::vector<double> update_ms, fit_ms;
  for (int i = 0; i < runs; ++i, stamp += 0.1) {
    const auto start = Clock::now();
    const SceneImageResult result = updateSceneFromImage(scene, scene_test::imageInput(image, stamp));
    update_ms.push_back(msSince(start));
    if (!result.cloud_error.empty() || result.detections != 2) {
      std::fprintf(stderr, "scene_benchmark: %dx%d: %zu detections, %s %s\n", width, height, result.detections,
                   result.cloud_error.c_str(), result.first_reason.c_str());
      return false;
    }
  }
  for (int i = 0; i < std::max(5, runs / 5); ++i) {
    const auto start = Clock::now();
    const std::string fit = scene.setupObject("Door", "door_again", scene_test::kDoorImageFields, stamp);
    fit_ms.push_back(msSince(start));
    scene.deleteObject("door_again");
    if (!fit.empty()) return false;
  }
  std::printf("BENCH scene_update_ms resolution=%dx%d objects=door value=%.3f\n", width, height, median(update_ms));
  std::printf("BENCH door_fit_ms resolution=%dx%d value=%.3f\n", width, height, median(fit_ms));
  return true;
}

void benchTracker(int runs) {
  PersistentDetections tracker;
  std::mt19937 random(11);
  std::normal_distribution<double> jitter(0.0, 0.01);
  const char* classes[] = {"sports_ball/yellow", "sports_ball/blue", "cup", "bottle", "person"};
  std::vector<RawDetection> batch;
  for (int i = 0; i < 50; ++i)
    batch.push_back(
        {classes[i % 5], 0.8, Eigen::Vector3d(1.0 + 0.6 * (i / 10), -1.5 + 0.6 * (i % 10) / 2.0, 0.8), nullptr});
  std::vector<double> us;
  double stamp = 0.0;
  for (int i = 0; i < runs; ++i, stamp += 0.1) {
    std::vector<RawDetection> noisy = batch;
    for (auto& d : noisy) d.position += Eigen::Vector3d(jitter(random), jitter(random), jitter(random));
    const auto start = Clock::now();
    tracker.update(stamp, noisy);
    tracker.prune(stamp);
    us.push_back(1000.0 * msSince(start));
  }
  std::printf("BENCH persistent_detections_update_us detections=50 tracks=%zu value=%.1f\n", tracker.all().size(),
              median(us));
}

void benchOccupancy(int pixel_step, int runs) {
  OccupancyParams params;
  params.pixel_step = pixel_step;
  OccupancyMap map(params);
  std::vector<std::shared_ptr<ImageCloud>> clouds = {scene_test::roomCloud(0.0, true),
                                                     scene_test::roomCloud(0.0, false)};
  std::vector<double> insert_ms, query_ms;
  CountShape doorway;
  doorway.kind = CountShape::Kind::Box;
  doorway.pose.translation() = Eigen::Vector3d(2.0, 0.0, 1.0);
  doorway.size = Eigen::Vector3d(0.6, 1.0, 2.0);
  std::size_t occupied = 0;
  for (int i = 0; i < runs; ++i) {
    const auto start = Clock::now();
    map.insert(*clouds[(i / 5) % 2]);  // the person comes and goes
    insert_ms.push_back(msSince(start));
    const auto query_start = Clock::now();
    occupied += map.occupiedIn(doorway).occupied;
    query_ms.push_back(msSince(query_start));
  }
  std::printf("BENCH octomap_insert_ms points=%zu pixel_step=%d voxels=%.2f value=%.3f\n",
              clouds[0]->organized.points.size(), pixel_step, params.resolution, median(insert_ms));
  std::printf("BENCH region_clear_query_ms pixel_step=%d occupied_seen=%zu value=%.3f\n", pixel_step, occupied,
              median(query_ms));
}
void benchHingeFit(int runs) {
  std::mt19937 random(7);
  std::normal_distribution<double> noise(0.0, 0.01);
  const Eigen::Vector2d axis(1.3, -0.5);
  std::vector<PanelObservation> frames;
  for (int i = 0; i < 16; ++i) {
    PanelObservation frame;
    frame.normal_yaw = M_PI + 2.0 * i * M_PI / 180.0;
    const Eigen::Vector2d normal(std::cos(frame.normal_yaw), std::sin(frame.normal_yaw));
    const Eigen::Vector2d along(-normal.y(), normal.x());
    for (int k = 0; k < 100; ++k) {
      const Eigen::Vector2d xy = axis + (0.05 + 0.8 * (k % 10) / 10.0) * along + noise(random) * normal;
      frame.points.emplace_back(xy.x(), xy.y(), 0.1 + 0.18 * (k / 10));
    }
    frames.push_back(std::move(frame));
  }
  std::vector<double> ms;
  HingeFitResult result;
  for (int i = 0; i < runs; ++i) {
    const auto start = Clock::now();
    fitHinge(frames, axis + Eigen::Vector2d(0.04, 0.03), HingeFitOptions{}, result);
    ms.push_back(msSince(start));
  }
  std::printf("BENCH door_hinge_fit_ms frames=16 points=100 axis_error_cm=%.2f value=%.3f\n",
              100.0 * (result.axis_xy - axis).norm(), median(ms));
}
}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::stoi(argv[1]) : 50;
  bool ok = benchScene(320, 180, runs);
  ok = benchScene(1280, 720, std::max(10, runs / 5)) && ok;
  benchTracker(runs * 20);
  for (int step : {1, 2, 4}) benchOccupancy(step, std::max(10, runs / 2));
  benchHingeFit(std::max(10, runs / 2));
  return ok ? 0 : 1;
}
