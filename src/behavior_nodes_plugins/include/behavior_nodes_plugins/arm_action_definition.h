#pragma once

#include <string>
#include <vector>

#include <behavior_core/node_definition.h>

#include "behavior_nodes_plugins/action_fields.h"
#include "behavior_nodes_plugins/joint_presets.h"

namespace behavior_nodes_plugins {

// Moves one arm to a joint goal (a preset or jointAnglesDeg) or its palm frame
// (<side>_palm_frame) to a pose relative to parentFrame.
class ArmActionDefinition : public behavior_core::ActionDefinition, public PoseGoal {
 public:
  ArmActionDefinition() {
    declareSide(fields(), &side);
    declareSpaceMode(fields(), &mode);
    std::vector<std::string> presets = armPresetNames();
    presets.push_back(kCustomPreset);
    fields()
        .declare("preset", &preset)
        .oneOf(presets)
        .optional()
        .describe("jointspace: a named posture, or custom for jointAnglesDeg.");
    declareJointAngles(fields(), &jointAnglesDeg, "arm",
                       "shoulder_pitch, shoulder_roll, shoulder_yaw, elbow, wrist_yaw, wrist_pitch, wrist_roll");
    declareFrame(fields(), "parentFrame", &parentFrame, "taskspace: frame the palm pose is relative to.").optional();
    declarePoseGoal(fields());
  }

  std::string side = "left";
  std::string mode = kJointspace;
  std::string preset = "home";
  std::vector<double> jointAnglesDeg = std::vector<double>(7, 0.0);
  std::string parentFrame = "pelvis";
};

}  // namespace behavior_nodes_plugins
