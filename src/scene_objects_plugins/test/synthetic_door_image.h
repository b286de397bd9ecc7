#pragma once
// A synthetic door image as the head camera would give it: a right-hinged panel 1.3 m ahead (its
// approach face spans world y -0.535 to 0.375, 2 m high) with its lever (spindle at y 0.3, 1.0 m up,
// the handle 5.5 cm out pointing toward the hinge, the 3 cm rose on the face), the wall behind it and the floor, seen
// from 1.5 m up pitched 30 deg down, ray-cast into an organized cloud (3 mm noise along the ray) with the detector's
// door_lever and door_panel masks. For the scene's tests and its benchmark.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include <behavior_msgs/DetectionArray.h>
#include <sensor_msgs/PointCloud2.h>

#include "scene_objects_plugins/scene_image_update.h"

namespace scene_test {

struct DoorImage {
  sensor_msgs::PointCloud2 cloud;
  behavior_msgs::DetectionArray detections;
  Eigen::Isometry3d camera_in_world = Eigen::Isometry3d::Identity();
  scene_objects_plugins::PinholeIntrinsics intrinsics;
};

// What a pixel's ray hits first: 0 nothing, 1 lever, 2 panel, 3 wall, 4 floor; depth along the ray.
inline int raycast(const Eigen::Vector3d& origin, const Eigen::Vector3d& ray, double& t) {
  struct Face {
    double x, y0, y1, z0, z1;
    int id;
  };
  const Face faces[] = {{1.245, 0.17, 0.30, 0.989, 1.011, 1},  // the handle, 5.5 cm out of the face
                        {1.30, -0.535, 0.375, 0.0, 2.0, 2},    // the panel's approach face
                        {1.36, -3.0, 3.0, 0.0, 2.5, 3}};       // the wall around the frame
  int hit = 0;
  t = std::numeric_limits<double>::infinity();
  for (const auto& f : faces) {
    if (ray.x() <= 0) break;
    const double s = (f.x - origin.x()) / ray.x();
    const Eigen::Vector3d p = origin + s * ray;
    if (s < t && p.y() >= f.y0 && p.y() <= f.y1 && p.z() >= f.z0 && p.z() <= f.z1) {
      t = s;
      hit = f.id;
    }
  }
  if (ray.x() > 0) {  // the rose: a 3 cm disc 6 mm out of the face around the spindle, part of the lever
    const double s = (1.294 - origin.x()) / ray.x();
    const Eigen::Vector3d p = origin + s * ray;
    if (s < t && std::hypot(p.y() - 0.3, p.z() - 1.0) <= 0.03) {
      t = s;
      hit = 1;
    }
  }
  if (ray.z() < 0) {
    const double s = -origin.z() / ray.z();
    if (s < t) {
      t = s;
      hit = 4;
    }
  }
  return hit;
}

inline DoorImage doorImage(int width, int height) {
  DoorImage image;
  const double f = 277.0 * width / 320.0;
  image.intrinsics = {f, f, width / 2.0, height / 2.0};
  Eigen::Matrix3d optical_to_level;
  optical_to_level << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  image.camera_in_world.linear() = Eigen::AngleAxisd(30.0 * M_PI / 180.0, Eigen::Vector3d::UnitY()) * optical_to_level;
  image.camera_in_world.translation() = Eigen::Vector3d(0, 0, 1.5);
  image.detections.image_width = width;
  image.detections.image_height = height;
  auto& cloud = image.cloud;
  cloud.header.frame_id = "camera";
  cloud.height = height;
  cloud.width = width;
  const char* names[] = {"x", "y", "z", "rgb"};
  for (int i = 0; i < 4; ++i) {
    sensor_msgs::PointField field;
    field.name = names[i];
    field.offset = 4 * i;
    field.datatype = sensor_msgs::PointField::FLOAT32;
    field.count = 1;
    cloud.fields.push_back(field);
  }
  cloud.point_step = 16;
  cloud.row_step = 16 * width;
  cloud.is_dense = false;
  cloud.data.resize(std::size_t(cloud.row_step) * height);
  std::vector<int> hits(std::size_t(width) * height);
  std::mt19937 random(7);
  std::normal_distribution<double> noise(0.0, 0.003);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      const Eigen::Vector3d d((u - image.intrinsics.cx) / f, (v - image.intrinsics.cy) / f, 1.0);
      double t = 0.0;
      const int hit = raycast(image.camera_in_world.translation(), image.camera_in_world.linear() * d, t);
      hits[std::size_t(v) * width + u] = hit;
      float xyzrgb[4] = {std::numeric_limits<float>::quiet_NaN(), 0, 0, 0};
      if (hit != 0) {
        const Eigen::Vector3d p = d * (t + noise(random));
        xyzrgb[0] = float(p.x());
        xyzrgb[1] = float(p.y());
        xyzrgb[2] = float(p.z());
      }
      const std::uint32_t rgb = hit == 2 ? 0x8a6a4a : hit == 1 ? 0xc0c0c8 : 0x9a9a9a;
      std::memcpy(&xyzrgb[3], &rgb, 4);
      std::memcpy(&cloud.data[std::size_t(v) * cloud.row_step + 16 * u], xyzrgb, 16);
    }
  for (const auto& [cls, id] : {std::pair<const char*, int>{"door_lever", 1}, {"door_panel", 2}}) {
    int u0 = width, v0 = height, u1 = -1, v1 = -1;
    for (int v = 0; v < height; ++v)
      for (int u = 0; u < width; ++u)
        if (hits[std::size_t(v) * width + u] == id) {
          u0 = std::min(u0, u), v0 = std::min(v0, v), u1 = std::max(u1, u), v1 = std::max(v1, v);
        }
    if (u1 < 0) continue;
    behavior_msgs::Detection detection;
    detection.class_name = cls;
    detection.confidence = 0.9f;
    detection.box.x_offset = u0;
    detection.box.y_offset = v0;
    detection.box.width = u1 - u0 + 1;
    detection.box.height = v1 - v0 + 1;
    detection.mask.encoding = "mono8";
    detection.mask.width = detection.box.width;
    detection.mask.height = detection.box.height;
    detection.mask.step = detection.box.width;
    detection.mask.data.resize(std::size_t(detection.mask.step) * detection.mask.height);
    for (int v = v0; v <= v1; ++v)
      for (int u = u0; u <= u1; ++u)
        detection.mask.data[std::size_t(v - v0) * detection.mask.step + (u - u0)] =
            hits[std::size_t(v) * width + u] == id ? 255 : 0;
    image.detections.detections.push_back(detection);
  }
  return image;
}

const Eigen::Vector3d kDoorImageSpindle(1.3, 0.3, 1.0);  // world
// A Door scene object's fields for this image's detector classes.
constexpr char kDoorImageFields[] = R"({"mechanismClass": "door_lever", "panelClass": "door_panel"})";

// The image as perception hands it to the scene, stamped (the image is restamped in place).
inline scene_objects_plugins::SceneImageInput imageInput(DoorImage& image, double stamp) {
  image.detections.header.stamp.fromSec(stamp);
  image.cloud.header.stamp.fromSec(stamp);
  scene_objects_plugins::SceneImageInput input;
  input.detections = &image.detections;
  input.cloud = &image.cloud;
  input.camera_in_world = image.camera_in_world;
  input.intrinsics = image.intrinsics;
  input.now = stamp;
  return input;
}

}  // namespace scene_test
