// Private to the library: conversions between Eigen and Bullet, and primitive shapes as Bullet
// collision shapes. Kept out of include/ so users never compile Bullet headers.
#pragma once

#include "bullet_sim/shapes.h"

#include <btBulletDynamicsCommon.h>

#include <Eigen/Geometry>
#include <memory>

namespace bullet_sim {
inline btVector3 toBt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
inline Eigen::Vector3d toEigen(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

inline btTransform toBt(const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.linear());
  return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), toBt(pose.translation()));
}

inline Eigen::Isometry3d toEigen(const btTransform& t) {
  const btQuaternion q = t.getRotation();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).toRotationMatrix();
  pose.translation() = toEigen(t.getOrigin());
  return pose;
}

inline Eigen::Isometry3d poseFrom(const btMatrix3x3& rotation, const btVector3& origin) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) pose.linear()(r, c) = rotation[r][c];
  pose.translation() = toEigen(origin);
  return pose;
}

// Bullet's own margins would round box corners by 4 cm on small shapes; primitives here are
// exact (btBoxShape and btCylinderShape keep their outer extents when margins are small).
inline std::unique_ptr<btCollisionShape> makeCollisionShape(const Shape& shape) {
  std::unique_ptr<btCollisionShape> out;
  switch (shape.type) {
    case ShapeType::Box: out = std::make_unique<btBoxShape>(toBt(shape.size * 0.5)); break;
    case ShapeType::Sphere: out = std::make_unique<btSphereShape>(shape.size.x()); break;
    case ShapeType::Cylinder:
      out = std::make_unique<btCylinderShapeZ>(btVector3(shape.size.x(), shape.size.x(), shape.size.z() * 0.5));
      break;
    case ShapeType::Capsule: out = std::make_unique<btCapsuleShapeZ>(shape.size.x(), shape.size.z()); break;
  }
  out->setMargin(0.002);
  return out;
}

// Principal inertia of a solid primitive of the given mass about its center.
inline Eigen::Vector3d primitiveInertia(const Shape& shape, double mass) {
  const Eigen::Vector3d& s = shape.size;
  switch (shape.type) {
    case ShapeType::Box:
      return mass / 12.0 *
             Eigen::Vector3d(s.y() * s.y() + s.z() * s.z(), s.x() * s.x() + s.z() * s.z(),
                             s.x() * s.x() + s.y() * s.y());
    case ShapeType::Sphere: return Eigen::Vector3d::Constant(0.4 * mass * s.x() * s.x());
    case ShapeType::Cylinder:
    case ShapeType::Capsule: {
      const double r = s.x(), h = s.z() + (shape.type == ShapeType::Capsule ? 2 * r : 0.0);
      const double side = mass * (3 * r * r + h * h) / 12.0;
      return Eigen::Vector3d(side, side, 0.5 * mass * r * r);
    }
  }
  return Eigen::Vector3d::Zero();
}
}  // namespace bullet_sim
