#pragma once

#include <string>
#include <vector>

#include <behavior_core/node_definition.h>

#include "behavior_nodes_plugins/action_fields.h"

namespace behavior_nodes_plugins {

// Moves a palm along a helix about an object-centric axis: from where the palm is when the action
// starts, turning rotationDeg about the axis while sliding translation along it (turn a lever,
// swing a door panel about its hinge). The axis is the x axis of screwAxisPose in objectFrame.
class ScrewPrimitiveActionDefinition : public behavior_core::ActionDefinition {
 public:
  ScrewPrimitiveActionDefinition() {
    using behavior_core::MirrorRule;
    using behavior_core::Unit;
    declareSide(fields(), &side);
    declareFrame(fields(), "objectFrame", &objectFrame, "Frame the screw axis is relative to (a scene object).");
    fields()
        .declare("screwAxisPose", &screwAxisPose)
        .mirrored(MirrorRule::Pose)
        .describe("[x, y, z (m), rollDeg, pitchDeg, yawDeg] in objectFrame; the screw axis is its x axis.");
    fields()
        .declare("translation", &translation, Unit::Meters)
        .optional()
        .range(-2.0, 2.0)
        .describe("Slide along the axis.");
    fields()
        .declare("rotationDeg", &rotationDeg, Unit::Degrees)
        .optional()
        .range(-360.0, 360.0)
        .mirrored(MirrorRule::Negate)
        .describe("Turn about the axis (right-handed).");
    fields()
        .declare("maxLinearSpeed", &maxLinearSpeed, Unit::MetersPerSecond)
        .optional()
        .range(0.01, 2.0)
        .describe("Palm speed limit along the helix.");
    fields()
        .declare("maxAngularSpeedDeg", &maxAngularSpeedDeg, Unit::DegreesPerSecond)
        .optional()
        .range(1.0, 360.0)
        .describe("Turning speed limit.");
    declareTolerances(fields(), &positionTolerance, &orientationToleranceDeg);
    declareHoldPoseInWorld(fields(), &holdPoseInWorld);
  }

  // Dry runs: the slower of the slide and the turn at their speed limits (the palm's distance
  // from the axis is only known on the robot).
  double nominalDuration() const override;

  std::string side = "right";
  std::string objectFrame = "world";
  std::vector<double> screwAxisPose = std::vector<double>(6, 0.0);
  double translation = 0.0;
  double rotationDeg = 0.0;
  double maxLinearSpeed = 0.1;
  double maxAngularSpeedDeg = 30.0;
  double positionTolerance = 0.05;
  double orientationToleranceDeg = 15.0;
  bool holdPoseInWorld = true;
};

}  // namespace behavior_nodes_plugins
