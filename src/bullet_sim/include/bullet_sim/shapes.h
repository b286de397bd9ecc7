// Primitive shapes shared by physics (collision), rendering and detection: the simulator's whole
// world is made of boxes, spheres, cylinders and capsules, so one small description serves all.
#pragma once

#include <Eigen/Geometry>
#include <string>

namespace bullet_sim {
enum class ShapeType {
  Box,       // size = full extents (x, y, z)
  Sphere,    // size.x() = radius
  Cylinder,  // size.x() = radius, size.z() = length along local z
  Capsule    // size.x() = radius, size.z() = length of the cylindrical part along local z
};

struct Shape {
  ShapeType type = ShapeType::Box;
  Eigen::Vector3d size = Eigen::Vector3d::Ones();

  static Shape box(double x, double y, double z) { return {ShapeType::Box, {x, y, z}}; }
  static Shape sphere(double r) { return {ShapeType::Sphere, {r, r, r}}; }
  static Shape cylinder(double r, double length) { return {ShapeType::Cylinder, {r, r, length}}; }
  static Shape capsule(double r, double length) { return {ShapeType::Capsule, {r, r, length}}; }
};

struct Color {
  float r = 0.7f, g = 0.7f, b = 0.7f;
};

// A visible part of a body, posed relative to the body's frame.
struct VisualPart {
  Shape shape;
  Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
  Color color;
  int instance = 0;  // semantic instance id; 0 = background (floor, walls, the robot)
};

// A visible part posed in the world, ready for the camera.
struct RenderItem {
  Shape shape;
  Eigen::Isometry3d world = Eigen::Isometry3d::Identity();
  Color color;
  int instance = 0;
};

// What a semantic instance id stands for: the detector reports `class_name`.
struct InstanceInfo {
  int id = 0;
  std::string object;      // world object name, e.g. "door"
  std::string part;        // e.g. "lever", "panel"; empty for single-part objects
  std::string class_name;  // detector class; empty = never detected
};
}  // namespace bullet_sim
