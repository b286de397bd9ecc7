#include "bullet_sim/rasterizer.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bullet_sim {
namespace {
constexpr int kSegments = 16;  // around the axis of spheres, cylinders and capsules
constexpr int kArcSteps = 6;   // per quarter circle of sphere and capsule profiles

// Revolves a (radius, z) profile, listed bottom to top, around z.
void lathe(const std::vector<std::pair<double, double>>& profile, std::vector<Eigen::Vector3d>& positions,
           std::vector<std::array<int, 3>>& triangles) {
  const int base = static_cast<int>(positions.size());
  for (const auto& [r, z] : profile)
    for (int j = 0; j < kSegments; ++j) {
      const double a = 2.0 * M_PI * j / kSegments;
      positions.emplace_back(r * std::cos(a), r * std::sin(a), z);
    }
  for (size_t i = 0; i + 1 < profile.size(); ++i)
    for (int j = 0; j < kSegments; ++j) {
      const int a = base + static_cast<int>(i) * kSegments + j;
      const int b = base + static_cast<int>(i) * kSegments + (j + 1) % kSegments;
      const int c = b + kSegments, d = a + kSegments;
      triangles.push_back({a, b, c});
      triangles.push_back({a, c, d});
    }
}

void arc(double radius, double z_center, double from, double to, std::vector<std::pair<double, double>>& profile) {
  for (int k = 0; k <= kArcSteps; ++k) {
    const double phi = from + (to - from) * k / kArcSteps;
    profile.emplace_back(radius * std::cos(phi), z_center + radius * std::sin(phi));
  }
}
}  // namespace

void tessellate(const Shape& shape, std::vector<Eigen::Vector3d>& positions,
                std::vector<std::array<int, 3>>& triangles) {
  positions.clear();
  triangles.clear();
  const Eigen::Vector3d& s = shape.size;
  switch (shape.type) {
    case ShapeType::Box: {
      const Eigen::Vector3d h = s * 0.5;
      for (int axis = 0; axis < 3; ++axis)
        for (double sign : {-1.0, 1.0}) {
          // Face corners counter-clockwise seen from outside: u x v = outward normal.
          Eigen::Vector3d n = Eigen::Vector3d::Zero(), u = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero();
          n[axis] = sign * h[axis];
          u[(axis + 1) % 3] = h[(axis + 1) % 3];
          v[(axis + 2) % 3] = sign * h[(axis + 2) % 3];
          const int base = static_cast<int>(positions.size());
          positions.push_back(n - u - v);
          positions.push_back(n + u - v);
          positions.push_back(n + u + v);
          positions.push_back(n - u + v);
          triangles.push_back({base, base + 1, base + 2});
          triangles.push_back({base, base + 2, base + 3});
        }
      return;
    }
    case ShapeType::Sphere: {
      std::vector<std::pair<double, double>> profile;
      arc(s.x(), 0.0, -M_PI / 2, 0.0, profile);
      profile.pop_back();
      arc(s.x(), 0.0, 0.0, M_PI / 2, profile);
      lathe(profile, positions, triangles);
      return;
    }
    case ShapeType::Cylinder:
      lathe({{0.0, -s.z() / 2}, {s.x(), -s.z() / 2}, {s.x(), s.z() / 2}, {0.0, s.z() / 2}}, positions, triangles);
      return;
    case ShapeType::Capsule: {
      std::vector<std::pair<double, double>> profile;
      arc(s.x(), -s.z() / 2, -M_PI / 2, 0.0, profile);
      arc(s.x(), s.z() / 2, 0.0, M_PI / 2, profile);
      lathe(profile, positions, triangles);
      return;
    }
  }
}

Rasterizer::Rasterizer(const PinholeModel& model, double near_clip) : model_(model), near_(near_clip) {}

void Rasterizer::render(const std::vector<RenderItem>& items, const Eigen::Isometry3d& world_T_camera,
                        RenderedImage& out) {
  const int n = model_.width * model_.height;
  out.width = model_.width;
  out.height = model_.height;
  out.rgb.assign(3 * n, 0);
  out.depth.assign(n, std::numeric_limits<float>::infinity());
  out.instance.assign(n, 0);
  const Eigen::Isometry3d camera_T_world = world_T_camera.inverse();
  // Light from above and behind the camera's usual view: a soft key light plus ambient.
  const Eigen::Vector3d light = Eigen::Vector3d(-0.3, 0.2, 1.0).normalized();
  for (const auto& item : items) {
    tessellate(item.shape, positions_, triangles_);
    const Eigen::Isometry3d camera_T_item = camera_T_world * item.world;
    for (auto& p : positions_) p = camera_T_item * p;
    for (const auto& t : triangles_) {
      const Eigen::Vector3d& a = positions_[t[0]];
      const Eigen::Vector3d& b = positions_[t[1]];
      const Eigen::Vector3d& c = positions_[t[2]];
      const Eigen::Vector3d normal = (b - a).cross(c - a);
      if (normal.dot(a) >= 0.0)  // back face (or edge-on): closed shapes never show it
        continue;
      const Eigen::Vector3d world_normal = (world_T_camera.linear() * normal).normalized();
      const double shade = 0.45 + 0.55 * std::max(0.0, world_normal.dot(light));
      const uint8_t rgb[3] = {static_cast<uint8_t>(std::min(255.0, 255.0 * item.color.r * shade)),
                              static_cast<uint8_t>(std::min(255.0, 255.0 * item.color.g * shade)),
                              static_cast<uint8_t>(std::min(255.0, 255.0 * item.color.b * shade))};
      drawTriangle(a, b, c, rgb, static_cast<uint16_t>(item.instance), out);
    }
  }
}

void Rasterizer::drawTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                              const uint8_t rgb[3], uint16_t instance, RenderedImage& out) {
  if (a.z() >= near_ && b.z() >= near_ && c.z() >= near_) {
    const Eigen::Vector3d v[3] = {a, b, c};
    rasterize(v, rgb, instance, out);
    return;
  }
  // Clip the polygon against the near plane (Sutherland-Hodgman), then fan it out.
  const Eigen::Vector3d in[3] = {a, b, c};
  Eigen::Vector3d poly[4];
  int count = 0;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d& p = in[i];
    const Eigen::Vector3d& q = in[(i + 1) % 3];
    const bool p_in = p.z() >= near_, q_in = q.z() >= near_;
    if (p_in) poly[count++] = p;
    if (p_in != q_in) poly[count++] = p + (q - p) * ((near_ - p.z()) / (q.z() - p.z()));
  }
  for (int i = 1; i + 1 < count; ++i) {
    const Eigen::Vector3d v[3] = {poly[0], poly[i], poly[i + 1]};
    rasterize(v, rgb, instance, out);
  }
}

void Rasterizer::rasterize(const Eigen::Vector3d* v, const uint8_t rgb[3], uint16_t instance, RenderedImage& out) {
  double x[3], y[3], w[3];
  for (int i = 0; i < 3; ++i) {
    w[i] = 1.0 / v[i].z();
    x[i] = model_.fx * v[i].x() * w[i] + model_.cx;
    y[i] = model_.fy * v[i].y() * w[i] + model_.cy;
  }
  const double area = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
  if (std::abs(area) < 1e-12) return;
  const int x0 = std::max(0, static_cast<int>(std::floor(std::min({x[0], x[1], x[2]}))));
  const int x1 = std::min(model_.width - 1, static_cast<int>(std::ceil(std::max({x[0], x[1], x[2]}))));
  const int y0 = std::max(0, static_cast<int>(std::floor(std::min({y[0], y[1], y[2]}))));
  const int y1 = std::min(model_.height - 1, static_cast<int>(std::ceil(std::max({y[0], y[1], y[2]}))));
  if (x0 > x1 || y0 > y1) return;
  const double inv_area = 1.0 / area;
  // Edge function e_i(px, py) is twice the signed area opposite vertex i; linear in px.
  auto edge = [&](int i, double px, double py) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    return ((x[k] - x[j]) * (py - y[j]) - (y[k] - y[j]) * (px - x[j])) * inv_area;
  };
  double dx[3];
  for (int i = 0; i < 3; ++i) dx[i] = -(y[(i + 2) % 3] - y[(i + 1) % 3]) * inv_area;
  for (int py = y0; py <= y1; ++py) {
    double l[3];
    for (int i = 0; i < 3; ++i) l[i] = edge(i, x0, py);  // pixel centers at integer coordinates
    int idx = py * model_.width + x0;
    for (int px = x0; px <= x1; ++px, ++idx) {
      if (l[0] >= 0 && l[1] >= 0 && l[2] >= 0) {
        // 1/z is affine in screen space: interpolate it, then invert.
        const float z = static_cast<float>(1.0 / (l[0] * w[0] + l[1] * w[1] + l[2] * w[2]));
        if (z < out.depth[idx]) {
          out.depth[idx] = z;
          out.instance[idx] = instance;
          out.rgb[3 * idx] = rgb[0];
          out.rgb[3 * idx + 1] = rgb[1];
          out.rgb[3 * idx + 2] = rgb[2];
        }
      }
      for (int i = 0; i < 3; ++i) l[i] += dx[i];
    }
  }
}
}  // namespace bullet_sim
