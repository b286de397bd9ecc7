#pragma once

#include <string>
#include <vector>

#include <behavior_core/node_definition.h>

#include "behavior_nodes_plugins/action_fields.h"

namespace behavior_nodes_plugins {

// Points the head: neck joint angles, or the head frame's orientation (pitch, yaw; the neck has no
// roll joint) relative to parentFrame.
class NeckActionDefinition : public behavior_core::ActionDefinition {
 public:
  NeckActionDefinition() {
    declareSpaceMode(fields(), &mode);
    declareJointAngles(fields(), &jointAnglesDeg, "neck", "neck_yaw, neck_pitch");
    declareFrame(fields(), "parentFrame", &parentFrame, "taskspace: frame the head orientation is relative to.")
        .optional();
    declarePitch(fields(), &pitchDeg);
    declareYaw(fields(), &yawDeg);
    declareTrajectoryDuration(fields(), &trajectoryDuration);
    declareTolerances(fields(), nullptr, &orientationToleranceDeg);
  }

  std::string mode = kJointspace;
  std::vector<double> jointAnglesDeg = std::vector<double>(2, 0.0);
  std::string parentFrame = "pelvis";
  double pitchDeg = 0.0, yawDeg = 0.0;
  double trajectoryDuration = 1.0;
  double orientationToleranceDeg = 10.0;
};

}  // namespace behavior_nodes_plugins
