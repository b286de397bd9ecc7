// The head camera's pinhole model and its configuration (robot YAML `head_camera:` block).
// Images follow the ROS optical convention: z forward, x right, y down.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <string>

namespace bullet_sim {
struct PinholeModel {
  int width = 320, height = 180;
  double fx = 0, fy = 0, cx = 0, cy = 0;

  // Square pixels, principal point at the image center. Pixel (u, v) has its center at integer
  // coordinates, as in ROS camera_info, so cx = width / 2 - 0.5.
  static PinholeModel fromHorizontalFov(int width, int height, double horizontal_fov_rad) {
    PinholeModel m;
    m.width = width;
    m.height = height;
    m.fx = m.fy = 0.5 * width / std::tan(0.5 * horizontal_fov_rad);
    m.cx = 0.5 * width - 0.5;
    m.cy = 0.5 * height - 0.5;
    return m;
  }

  // The optical-frame point seen at pixel (u, v) with depth z.
  Eigen::Vector3d backProject(double u, double v, double z) const { return {(u - cx) / fx * z, (v - cy) / fy * z, z}; }
};

struct CameraConfig {
  std::string frame = "head_camera_left_optical_frame";
  int width = 320, height = 180;
  int full_res_width = 1280, full_res_height = 720;
  double horizontal_fov_deg = 110.0;
  double rate = 10.0;
  double min_range = 0.1, max_range = 12.0;
  double baseline = 0.05;            // m, the stereo pair's
  double disparity_sigma_px = 0.15;  // matching noise at full resolution

  PinholeModel model() const {
    return PinholeModel::fromHorizontalFov(width, height, horizontal_fov_deg * M_PI / 180.0);
  }
  // Focal length in full-resolution pixels: stereo depth noise is set where disparity is matched.
  double fullResolutionFocal() const { return model().fx * full_res_width / width; }
};

// Reads the `head_camera:` block of a robot YAML file; missing keys keep their defaults.
CameraConfig loadCameraConfig(const std::string& robot_yaml_path);
}  // namespace bullet_sim
