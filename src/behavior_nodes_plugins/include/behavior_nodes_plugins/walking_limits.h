#pragma once

#include <cstddef>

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
  int stance_correction_steps = 6;         // the most corrective steps after a plan (/wbc/stance_correction/max_steps)
  double leg_weight_shift_time = 1.0;      // s the weight takes to move off a leg before it moves (/wbc/leg_weight_shift_time)
};

// How long a plan of `steps` steps takes (swing and transfer 0: the defaults), with its corrective
// steps: each starts and ends standing, so it takes about two steps' time.
inline double walkNominalDuration(std::size_t steps, double swing, double transfer, const WalkingLimits& limits) {
  const double step_time = (swing > 0.0 ? swing : limits.default_swing_duration) +
                           (transfer > 0.0 ? transfer : limits.default_transfer_duration);
  return step_time * (static_cast<double>(steps) + 2.0 * limits.stance_correction_steps);
}

}  // namespace behavior_nodes_plugins
