// Times one head-camera frame (render + depth noise + detections + point back-projection) in a
// world, at a given resolution, from the robot's start pose. Prints the mean milliseconds.
//   camera_benchmark <robot.yaml> <world.yaml> <width> <height> [frames]
#include "bullet_sim/camera_model.h"
#include "bullet_sim/depth_noise.h"
#include "bullet_sim/detector.h"
#include "bullet_sim/physics_world.h"
#include "bullet_sim/rasterizer.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
  using namespace bullet_sim;
  if (argc < 5) {
    std::fprintf(stderr, "usage: %s robot.yaml world.yaml width height [frames]\n", argv[0]);
    return 2;
  }
  const RobotConfig robot = loadRobotConfig(argv[1]);
  CameraConfig camera = loadCameraConfig(argv[1]);
  camera.width = std::atoi(argv[3]);
  camera.height = std::atoi(argv[4]);
  const int frames = argc > 5 ? std::atoi(argv[5]) : 50;
  PhysicsWorld world(randomized(loadWorldFile(argv[2]), 0), robot);
  Eigen::Isometry3d pose;
  if (!world.framePose(camera.frame, pose)) return 1;
  Rasterizer rasterizer(camera.model());
  StereoDepthNoise noise(camera);
  SeededRandom random(1);
  RenderedImage image;
  std::vector<RenderItem> items;
  std::vector<float> cloud(4 * camera.width * camera.height);
  size_t detections = 0;
  const auto start = std::chrono::steady_clock::now();
  for (int f = 0; f < frames; ++f) {
    items.clear();
    world.collectRenderItems(items);
    rasterizer.render(items, pose, image);
    detections += detect(image, world.instances(), DetectorConfig{}, random).size();
    noise.apply(image.depth, image.width, image.height, random);
    const PinholeModel& m = rasterizer.model();
    for (int v = 0; v < m.height; ++v)
      for (int u = 0; u < m.width; ++u) {
        const Eigen::Vector3d p = m.backProject(u, v, image.depth[v * m.width + u]);
        float* out = &cloud[4 * (v * m.width + u)];
        out[0] = p.x(), out[1] = p.y(), out[2] = p.z();
      }
  }
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() / frames;
  std::printf("%.3f %zu %zu\n", ms, items.size(), detections / frames);
  return 0;
}
