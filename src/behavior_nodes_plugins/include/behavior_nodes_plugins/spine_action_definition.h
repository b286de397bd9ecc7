#pragma once

#include <string>
#include <vector>

#include <behavior_core/node_definition.h>

#include "behavior_nodes_plugins/action_fields.h"

namespace behavior_nodes_plugins {

// Bends the torso: spine joint angles, or the chest frame's orientation relative to parentFrame.
class SpineActionDefinition : public behavior_core::ActionDefinition {
 public:
  SpineActionDefinition() {
    declareSpaceMode(fields(), &mode);
    declareJointAngles(fields(), &jointAnglesDeg, "spine", "spine_yaw, spine_pitch, spine_roll");
    declareFrame(fields(), "parentFrame", &parentFrame, "taskspace: frame the chest orientation is relative to.")
        .optional();
    declareRoll(fields(), &rollDeg);
    declarePitch(fields(), &pitchDeg);
    declareYaw(fields(), &yawDeg);
    declareTrajectoryDuration(fields(), &trajectoryDuration);
    declareTolerances(fields(), nullptr, &orientationToleranceDeg);
    declareHoldPoseInWorld(fields(), &holdPoseInWorld);
  }

  std::string mode = kJointspace;
  std::vector<double> jointAnglesDeg = std::vector<double>(3, 0.0);
  std::string parentFrame = "pelvis";
  double rollDeg = 0.0, pitchDeg = 0.0, yawDeg = 0.0;
  double trajectoryDuration = 2.0;
  double orientationToleranceDeg = 10.0;
  bool holdPoseInWorld = false;
};

}  // namespace behavior_nodes_plugins
