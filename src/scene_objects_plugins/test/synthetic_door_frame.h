#pragma once
// A door as bullet_sim builds it (door.h), as depth points in world the way a camera 1.5 m in front
// sees them (a 1 cm grid, noise along each ray), with the Door object's frames on its face: what
// the DoorFrame and DoorRoute gtests perceive.
#include <cmath>
#include <memory>
#include <random>

#include <Eigen/Geometry>

#include "scene_objects_plugins/image_cloud.h"
#include "scene_objects_plugins/scene.h"

namespace scene_test {

using scene_objects_plugins::ImageCloud;

inline const Eigen::Vector3d kCamera(-1.5, 0.1, 1.5);

// The simulator's door (bullet_sim door.h) in the door's frame: the doorway's middle on the floor,
// +x through it away from the camera. A pull panel is flush with the near face of the posts, a
// push panel with the far face (inset: the posts stand in front of it).
struct Door {
  bool push = false;
  bool hinge_right = true;  // as the camera sees it: -y
  double open_deg = 0.0;    // toward the camera when pull, away when push
  double width = 0.91, thickness = 0.045, frame_depth = 0.14, post_width = 0.08, gap = 0.004;
  double mechanism_height = 1.0, mechanism_inset = 0.075;
  bool with_posts = true;

  double side() const { return hinge_right ? -1.0 : 1.0; }  // the hinge's y sign
  Eigen::Vector2d hingeAxis() const { return {push ? frame_depth / 2 : -frame_depth / 2, side() * width / 2}; }
  // From the hinge toward the latch along the panel, and the face's normal toward the camera.
  Eigen::Vector2d alongPanel() const {
    const double turn = (push ? 1.0 : -1.0) * side() * open_deg * M_PI / 180.0;  // away / toward the camera
    return Eigen::Rotation2Dd(turn) * Eigen::Vector2d(0.0, -side());
  }
  Eigen::Vector2d faceNormal() const {
    const Eigen::Vector2d a = alongPanel();
    Eigen::Vector2d n(-a.y(), a.x());
    return n.x() < 0 ? n : -n;
  }
  // The point of the face toward the camera at s along the panel from its hinge edge.
  Eigen::Vector2d face(double s) const {
    const Eigen::Vector2d near_face_hinge = hingeAxis() + (push ? thickness : 0.0) * faceNormal();
    return near_face_hinge + (gap + s) * alongPanel();
  }
  double panelWidth() const { return width - 2 * gap; }
};

inline Eigen::Isometry3d onFace(const Door& d, double s) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  const Eigen::Vector2d n = d.faceNormal();
  const Eigen::Vector3d x(n.x(), n.y(), 0.0), z = Eigen::Vector3d::UnitZ();
  pose.linear().col(0) = x;
  pose.linear().col(1) = z.cross(x);
  pose.linear().col(2) = z;
  const Eigen::Vector2d p = d.face(s);
  pose.translation() = Eigen::Vector3d(p.x(), p.y(), d.mechanism_height);
  return pose;
}

inline std::shared_ptr<ImageCloud> doorCloud(const Door& d, double sigma_at_1m, unsigned seed = 1) {
  auto cloud = std::make_shared<ImageCloud>();
  cloud->stamp = 2.0;
  cloud->viewpoint = kCamera;
  std::mt19937 random(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  auto add = [&](const Eigen::Vector2d& xy, double z) {
    Eigen::Vector3d p(xy.x(), xy.y(), z);
    const Eigen::Vector3d ray = p - kCamera;
    p += ray.normalized() * noise(random) * sigma_at_1m * ray.squaredNorm();
    cloud->points.push_back(p.cast<float>());
  };
  const double near = -d.frame_depth / 2, step = 0.01;
  for (double z = 0.0; z <= 2.0; z += step) {
    for (double s = 0.0; s <= d.panelWidth(); s += step) add(d.face(s), z);
    if (!d.with_posts) continue;
    for (double sign : {-1.0, 1.0}) {
      // The posts' and the wall's near faces.
      for (double y = d.width / 2; y <= d.width / 2 + d.post_width + 0.3; y += step) add({near, sign * y}, z);
      // The jambs, where no closed panel hides them: in front of a push panel's face.
      const double jamb_end = d.open_deg > 0 ? -near : (d.push ? -near - d.thickness : near);
      for (double x = near; x <= jamb_end; x += step) add({x, sign * d.width / 2}, z);
    }
  }
  return cloud;
}

// The Door object's frames "door" (the mechanism) and "door/hinge", as tf2 would give them.
inline scene_objects_plugins::Scene::FrameLookup doorFrames(const Door& d) {
  const Eigen::Isometry3d mechanism = onFace(d, d.panelWidth() - d.mechanism_inset), hinge = onFace(d, 0.0);
  return [=](const std::string& frame, Eigen::Isometry3d& pose) -> std::string {
    if (frame == "door")
      pose = mechanism;
    else if (frame == "door/hinge")
      pose = hinge;
    else
      return "tf2: no " + frame;
    return "";
  };
}

}  // namespace scene_test
