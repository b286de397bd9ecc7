#pragma once
// The fields of a shape posed in a frame, declared once for every node type that checks one
// (ShapeContainsCondition: points in it; RegionClearCondition: occupied voxels in it), and the
// scene query they make. The panel's scene markers draw them by these names.
#include <string>

#include <behavior_core/behavior_scene.h>
#include <behavior_core/field.h>

namespace scene_objects_plugins {

struct ShapeFields {
  std::string shape = "sphere";  // sphere | capsule | box
  std::string parentFrame = "pelvis";
  double x = 0.0, y = 0.0, z = 0.0, rollDeg = 0.0, pitchDeg = 0.0, yawDeg = 0.0;
  double radius = 0.1;                           // sphere, capsule
  double length = 0.2;                           // capsule, along its z
  double sizeX = 0.2, sizeY = 0.2, sizeZ = 0.2;  // box
};

// shape, parentFrame, x, y, z, rollDeg, pitchDeg, yawDeg, radius, length, sizeX, sizeY, sizeZ.
void declareShapeFields(behavior_core::FieldSet& fields, ShapeFields& shape);

// The scene query of the shape; data older than max_age seconds is refused as stale.
behavior_core::ShapeQuery shapeQuery(const ShapeFields& shape, double max_age);

}  // namespace scene_objects_plugins
