// A z-buffer rasterizer for the simulator's primitive shapes: color, depth and instance ids per
// pixel in one pass. Far cheaper than ray casting each pixel through Bullet (measured ~43 ms per
// 320x180 frame), and it sees exactly the shapes the physics simulates.
#pragma once

#include "bullet_sim/camera_model.h"
#include "bullet_sim/shapes.h"

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <vector>

namespace bullet_sim {
struct RenderedImage {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;        // row-major, 3 bytes per pixel
  std::vector<float> depth;        // m along the optical axis; +inf where nothing was hit
  std::vector<uint16_t> instance;  // 0 = background
};

class Rasterizer {
 public:
  explicit Rasterizer(const PinholeModel& model, double near_clip = 0.05);

  // world_T_camera: the optical frame's pose in the world.
  void render(const std::vector<RenderItem>& items, const Eigen::Isometry3d& world_T_camera, RenderedImage& out);
  const PinholeModel& model() const { return model_; }

 private:
  void drawTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, const uint8_t rgb[3],
                    uint16_t instance, RenderedImage& out);
  void rasterize(const Eigen::Vector3d* v, const uint8_t rgb[3], uint16_t instance, RenderedImage& out);

  PinholeModel model_;
  double near_;
  std::vector<Eigen::Vector3d> positions_;     // scratch: one shape's vertices
  std::vector<std::array<int, 3>> triangles_;  // scratch: one shape's faces
};

// Tessellates a primitive into outward-facing triangles (counter-clockwise seen from outside).
void tessellate(const Shape& shape, std::vector<Eigen::Vector3d>& positions,
                std::vector<std::array<int, 3>>& triangles);
}  // namespace bullet_sim
