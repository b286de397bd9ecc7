#include "scene_objects_plugins/shape_fields.h"

#include <utility>

namespace scene_objects_plugins {

using behavior_core::FieldKind;
using behavior_core::Unit;

void declareShapeFields(behavior_core::FieldSet& fields, ShapeFields& s) {
  fields.declare("shape", &s.shape).oneOf({"sphere", "capsule", "box"}).optional().describe("The volume checked.");
  fields.declare("parentFrame", &s.parentFrame).as(FieldKind::FrameName).describe("The frame the shape is posed in.");
  for (auto [name, member] : {std::pair<const char*, double*>{"x", &s.x}, {"y", &s.y}, {"z", &s.z}})
    fields.declare(name, member, Unit::Meters).range(-10.0, 10.0).optional().describe("The shape's center.");
  for (auto [name, member] :
       {std::pair<const char*, double*>{"rollDeg", &s.rollDeg}, {"pitchDeg", &s.pitchDeg}, {"yawDeg", &s.yawDeg}})
    fields.declare(name, member, Unit::Degrees).range(-360.0, 360.0).optional().describe("The shape's orientation.");
  fields.declare("radius", &s.radius, Unit::Meters).range(0.001, 5.0).optional().describe("Sphere, capsule.");
  fields.declare("length", &s.length, Unit::Meters).range(0.0, 10.0).optional().describe("Capsule, along its z.");
  for (auto [name, member] :
       {std::pair<const char*, double*>{"sizeX", &s.sizeX}, {"sizeY", &s.sizeY}, {"sizeZ", &s.sizeZ}})
    fields.declare(name, member, Unit::Meters).range(0.001, 10.0).optional().describe("Box: its full extent.");
}

behavior_core::ShapeQuery shapeQuery(const ShapeFields& s, double max_age) {
  behavior_core::ShapeQuery query;
  query.shape = s.shape;
  query.frame = s.parentFrame;
  query.x = s.x, query.y = s.y, query.z = s.z;
  query.roll_deg = s.rollDeg, query.pitch_deg = s.pitchDeg, query.yaw_deg = s.yawDeg;
  query.radius = s.radius, query.length = s.length;
  query.size_x = s.sizeX, query.size_y = s.sizeY, query.size_z = s.sizeZ;
  query.max_age = max_age;
  return query;
}

}  // namespace scene_objects_plugins
