#pragma once

#include <string>
#include <vector>

#include <behavior_core/node_definition.h>

#include "behavior_nodes_plugins/action_fields.h"

namespace behavior_nodes_plugins {

// Lifts one leg and holds it while the robot balances on the other: leg joint angles, or the
// sole frame (<side>_sole_frame) at a pose relative to parentFrame.
class LegActionDefinition : public behavior_core::ActionDefinition {
 public:
  LegActionDefinition() {
    declareSide(fields(), &side);
    declareSpaceMode(fields(), &mode);
    declareJointAngles(fields(), &jointAnglesDeg, "leg",
                       "hip_yaw, hip_roll, hip_pitch, knee, ankle_pitch, ankle_roll");
    declareFrame(fields(), "parentFrame", &parentFrame, "taskspace: frame the sole pose is relative to.").optional();
    declarePosition(fields(), &x, &y, &z);
    declareRoll(fields(), &rollDeg);
    declarePitch(fields(), &pitchDeg);
    declareYaw(fields(), &yawDeg);
    declareTrajectoryDuration(fields(), &trajectoryDuration);
    declareTolerances(fields(), &positionTolerance, &orientationToleranceDeg);
    declareHoldPoseInWorld(fields(), &holdPoseInWorld);
  }

  std::string side = "left";
  std::string mode = kJointspace;
  std::vector<double> jointAnglesDeg = std::vector<double>(6, 0.0);
  std::string parentFrame = "pelvis";
  double x = 0.0, y = 0.0, z = 0.0;
  double rollDeg = 0.0, pitchDeg = 0.0, yawDeg = 0.0;
  double trajectoryDuration = 2.0;
  double positionTolerance = 0.03;
  double orientationToleranceDeg = 10.0;
  bool holdPoseInWorld = false;
};

}  // namespace behavior_nodes_plugins
