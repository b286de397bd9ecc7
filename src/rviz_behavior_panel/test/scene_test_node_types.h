#pragma once
// Test-only node types whose fields carry the names the 3D scene reads (see authoring_geometry.h),
// standing in for the arm, walk and screw actions. Each waits `duration` on the robot side.

#include <string>
#include <vector>

#include <behavior_core/node_definition.h>
#include <behavior_core/record_list_field.h>

namespace panel_test_nodes {

using behavior_core::FieldKind;
using behavior_core::MirrorRule;
using behavior_core::Unit;

class TimedDefinition : public behavior_core::ActionDefinition {
 public:
  TimedDefinition() { fields().declare("duration", &duration, Unit::Seconds).min(0.0).optional(); }
  double duration = 0.5;
};

class HandPoseDefinition : public TimedDefinition {
 public:
  HandPoseDefinition() {
    fields().declare("side", &side).oneOf({"left", "right"}).mirrored(MirrorRule::SwapSides);
    fields().declare("parentFrame", &parentFrame).as(FieldKind::FrameName);
    fields().declare("x", &x, Unit::Meters);
    fields().declare("y", &y, Unit::Meters).mirrored(MirrorRule::Negate);
    fields().declare("z", &z, Unit::Meters);
    fields().declare("rollDeg", &rollDeg, Unit::Degrees).mirrored(MirrorRule::Negate);
    fields().declare("pitchDeg", &pitchDeg, Unit::Degrees);
    fields().declare("yawDeg", &yawDeg, Unit::Degrees).mirrored(MirrorRule::Negate);
  }
  std::string side = "left";
  std::string parentFrame = "world";
  double x = 0, y = 0, z = 0, rollDeg = 0, pitchDeg = 0, yawDeg = 0;
};

struct Step {
  std::string side = "left";
  double x = 0, y = 0, z = 0, yawDeg = 0;
  void declareColumns(behavior_core::FieldSet& columns) {
    columns.declare("side", &side).oneOf({"left", "right"}).mirrored(MirrorRule::SwapSides);
    columns.declare("x", &x, Unit::Meters);
    columns.declare("y", &y, Unit::Meters).mirrored(MirrorRule::Negate);
    columns.declare("z", &z, Unit::Meters);
    columns.declare("yawDeg", &yawDeg, Unit::Degrees).mirrored(MirrorRule::Negate);
  }
};

class WalkDefinition : public TimedDefinition {
 public:
  WalkDefinition() {
    fields().declare("parentFrame", &parentFrame).as(FieldKind::FrameName);
    fields().declare("mode", &mode).oneOf({"goal", "footsteps"}).optional();
    fields().declare("x", &x, Unit::Meters).optional();
    fields().declare("y", &y, Unit::Meters).optional().mirrored(MirrorRule::Negate);
    fields().declare("yawDeg", &yawDeg, Unit::Degrees).optional().mirrored(MirrorRule::Negate);
    fields().declare("footsteps", &footsteps).optional();
  }
  std::string parentFrame = "world";
  std::string mode = "footsteps";
  double x = 0, y = 0, yawDeg = 0;
  std::vector<Step> footsteps;
};

class ScrewDefinition : public TimedDefinition {
 public:
  ScrewDefinition() {
    fields().declare("side", &side).oneOf({"left", "right"}).mirrored(MirrorRule::SwapSides);
    fields().declare("objectFrame", &objectFrame).as(FieldKind::FrameName);
    fields().declare("screwAxisPose", &screwAxisPose).mirrored(MirrorRule::Pose);
    fields().declare("translation", &translation, Unit::Meters);
    fields().declare("rotationDeg", &rotationDeg, Unit::Degrees);
  }
  std::string side = "right";
  std::string objectFrame = "world";
  std::vector<double> screwAxisPose{0, 0, 0, 0, 0, 0};
  double translation = 0, rotationDeg = 0;
};

// A shape volume at a pose, as a shape-contains condition would hold it.
class ShapeDefinition : public HandPoseDefinition {
 public:
  ShapeDefinition() {
    fields().declare("shape", &shape).oneOf({"sphere", "capsule"});
    fields().declare("radius", &radius, Unit::Meters).min(0.0);
    fields().declare("length", &length, Unit::Meters).min(0.0);
  }
  std::string shape = "capsule";
  double radius = 0.1, length = 0.3;
};

}  // namespace panel_test_nodes
