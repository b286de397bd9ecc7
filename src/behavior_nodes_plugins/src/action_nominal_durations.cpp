// Dry-run durations of the action types whose time is not a trajectoryDuration field.
#include <algorithm>
#include <cmath>

#include "behavior_nodes_plugins/footstep_resolution.h"
#include "behavior_nodes_plugins/pose_math.h"
#include "behavior_nodes_plugins/screw_primitive_action_definition.h"
#include "behavior_nodes_plugins/walk_action_definition.h"

namespace behavior_nodes_plugins {

WalkingLimits dryRunWalkingLimits() {
  WalkingLimits limits;
  limits.max_step_length = 0.4;
  limits.planned_step_length = 0.2;
  limits.max_step_width = 0.4;
  limits.min_step_width = 0.14;
  limits.nominal_step_width = 0.2;
  limits.max_step_yaw_deg = 30.0;
  limits.default_swing_duration = 0.7;
  limits.default_transfer_duration = 0.3;
  limits.leg_weight_shift_time = 1.0;
  return limits;
}

double WalkActionDefinition::nominalDuration() const {
  const WalkingLimits limits = dryRunWalkingLimits();
  std::size_t steps = footsteps.size();
  if (mode == kWalkToGoal) {
    const GroundPose origin;
    steps = planTurnWalkTurn(soleInStance(origin, FootSide::Left, limits.nominal_step_width),
                             soleInStance(origin, FootSide::Right, limits.nominal_step_width),
                             resolveGoalStance(Eigen::Isometry3d::Identity(), x, y, yawDeg), limits)
                .size();
  }
  return walkNominalDuration(steps, swingDuration, transferDuration, limits);
}

double ScrewPrimitiveActionDefinition::nominalDuration() const {
  return std::max(std::abs(translation) / maxLinearSpeed, std::abs(rotationDeg) / maxAngularSpeedDeg);
}

}  // namespace behavior_nodes_plugins
