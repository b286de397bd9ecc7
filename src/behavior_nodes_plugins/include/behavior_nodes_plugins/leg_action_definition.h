#pragma once

#include <string>
#include <vector>

#include <behavior_core/node_definition.h>

#include "behavior_nodes_plugins/action_fields.h"

namespace behavior_nodes_plugins {

// Lifts one leg and holds it while the robot balances on the other: leg joint angles, or the
// sole frame (<side>_sole_frame) at a pose relative to parentFrame.
class LegActionDefinition : public behavior_core::ActionDefinition, public PoseGoal {
 public:
  LegActionDefinition() {
    declareSide(fields(), &side);
    declareSpaceMode(fields(), &mode);
    declareJointAngles(fields(), &jointAnglesDeg, "leg", "hip_yaw, hip_roll, hip_pitch, knee, ankle_pitch, ankle_roll");
    declareFrame(fields(), "parentFrame", &parentFrame, "taskspace: frame the sole pose is relative to.").optional();
    declarePoseGoal(fields());
  }

  std::string side = "left";
  std::string mode = kJointspace;
  std::vector<double> jointAnglesDeg = std::vector<double>(6, 0.0);
  std::string parentFrame = "pelvis";
};

}  // namespace behavior_nodes_plugins
