#pragma once

#include <string>

#include <behavior_core/node_definition.h>

#include "behavior_nodes_plugins/action_fields.h"

namespace behavior_nodes_plugins {

// Moves the pelvis (height, lean, shift over the feet) to a pose relative to parentFrame; the
// controller keeps the feet planted and the robot balanced.
class PelvisActionDefinition : public behavior_core::ActionDefinition, public PoseGoal {
 public:
  PelvisActionDefinition() {
    declareFrame(fields(), "parentFrame", &parentFrame, "Frame the pelvis pose is relative to.");
    declarePoseGoal(fields());
  }

  std::string parentFrame = "world";
};

}  // namespace behavior_nodes_plugins
