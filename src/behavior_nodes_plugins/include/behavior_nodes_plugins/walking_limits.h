#pragma once

namespace behavior_nodes_plugins {

// The controller's step limits and default step timing (/wbc/walking/* on the parameter server);
// these defaults stand where a parameter is absent.
struct WalkingLimits {
  double max_step_length = 0.4;            // m, forward offset of the landing foot from the standing foot
  double planned_step_length = 0.2;        // m, what planners use (at most max_step_length): a stable stride
  double nominal_step_width = 0.2;         // m, lateral distance between the soles when standing
  double max_step_yaw_deg = 30.0;          // deg, yaw change of one step
  double default_swing_duration = 0.7;     // s
  double default_transfer_duration = 0.3;  // s
};

}  // namespace behavior_nodes_plugins
