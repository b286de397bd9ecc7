#pragma once

#include <string>
#include <vector>

#include <behavior_core/node_definition.h>

#include "behavior_nodes_plugins/action_fields.h"
#include "behavior_nodes_plugins/joint_presets.h"

namespace behavior_nodes_plugins {

// Opens or closes one hand: a grip preset or six joint angles.
class HandActionDefinition : public behavior_core::ActionDefinition {
 public:
  HandActionDefinition() {
    declareSide(fields(), &side);
    std::vector<std::string> grips = handGripNames();
    grips.push_back(kCustomPreset);
    fields().declare("grip", &grip).oneOf(grips).optional().describe("A grip preset, or custom for jointAnglesDeg.");
    declareJointAngles(fields(), &jointAnglesDeg, "hand",
                       "thumb_rotation, thumb_flex, index_flex, middle_flex, ring_flex, pinky_flex");
    declareTrajectoryDuration(fields(), &trajectoryDuration);
  }

  std::string side = "right";
  std::string grip = "open";
  std::vector<double> jointAnglesDeg = std::vector<double>(6, 0.0);
  double trajectoryDuration = 1.0;
};

}  // namespace behavior_nodes_plugins
