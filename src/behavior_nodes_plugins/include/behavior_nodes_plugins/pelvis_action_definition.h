#pragma once

#include <string>

#include <behavior_core/node_definition.h>

#include "behavior_nodes_plugins/action_fields.h"

namespace behavior_nodes_plugins {

// Moves the pelvis (height, lean, shift over the feet) to a pose relative to parentFrame; the
// controller keeps the feet planted and the robot balanced.
class PelvisActionDefinition : public behavior_core::ActionDefinition {
 public:
  PelvisActionDefinition() {
    declareFrame(fields(), "parentFrame", &parentFrame, "Frame the pelvis pose is relative to.");
    declarePosition(fields(), &x, &y, &z);
    declareRoll(fields(), &rollDeg);
    declarePitch(fields(), &pitchDeg);
    declareYaw(fields(), &yawDeg);
    declareTrajectoryDuration(fields(), &trajectoryDuration);
    declareTolerances(fields(), &positionTolerance, &orientationToleranceDeg);
    declareHoldPoseInWorld(fields(), &holdPoseInWorld);
  }

  std::string parentFrame = "world";
  double x = 0.0, y = 0.0, z = 0.0;
  double rollDeg = 0.0, pitchDeg = 0.0, yawDeg = 0.0;
  double trajectoryDuration = 2.0;
  double positionTolerance = 0.03;
  double orientationToleranceDeg = 10.0;
  bool holdPoseInWorld = false;
};

}  // namespace behavior_nodes_plugins
