// Dry-run durations of the action types whose time is not a trajectoryDuration field.
#include <algorithm>
#include <cmath>

#include "behavior_nodes_plugins/footstep_resolution.h"
#include "behavior_nodes_plugins/pose_math.h"
#include "behavior_nodes_plugins/screw_primitive_action_definition.h"
#include "behavior_nodes_plugins/walk_action_definition.h"

namespace behavior_nodes_plugins {

double WalkActionDefinition::nominalDuration() const {
  const WalkingLimits limits;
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
