#pragma once
// The controller's walking limits as the footstep planners use them: behavior_msgs/WalkingLimits,
// which the controller publishes (latched, /wbc/walking_limits) from its own parameters. The
// behavior side keeps no copy of the robot's values; only a dry run, which has no controller,
// plans with the estimate below.

#include <cstddef>

#include <behavior_msgs/WalkingLimits.h>

namespace behavior_nodes_plugins {

using WalkingLimits = behavior_msgs::WalkingLimits;

// How long the steps of a plan take (swing and transfer <= 0: the limits' defaults). What the
// controller adds on its own (weight shifts, corrective steps) it reports in its status
// (CommandStatus.expected_completion); this does not guess it.
inline double walkNominalDuration(std::size_t steps, double swing, double transfer, const WalkingLimits& limits) {
  const double step_time = (swing > 0.0 ? swing : limits.default_swing_duration) +
                           (transfer > 0.0 ? transfer : limits.default_transfer_duration);
  return step_time * static_cast<double>(steps);
}

// The step limits a dry run plans with, in place of a controller's: 0.2 m strides (at most 0.4),
// 0.2 m stance, 30 deg turns, 1 s steps. A dry run's durations are estimates for authoring, not the robot's.
WalkingLimits dryRunWalkingLimits();

}  // namespace behavior_nodes_plugins
