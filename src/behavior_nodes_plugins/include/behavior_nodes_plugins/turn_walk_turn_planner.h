#pragma once
// Footsteps from the current stance to a goal stance on flat ground: turn in place toward the goal
// (or away from it, walking backward, when that turns less), walk straight, turn in place to the
// goal heading, and end with both feet squared at the goal. Steps alternate feet and stay within
// the robot's step length and step yaw limits.

#include <vector>

#include "behavior_nodes_plugins/walking_limits.h"

namespace behavior_nodes_plugins {

enum class FootSide { Left, Right };

// A pose on the ground: position and heading (rad).
struct GroundPose {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
};

struct PlannedStep {
  FootSide side = FootSide::Left;
  GroundPose sole;  // where the sole lands
};

// The stance (the point midway between the soles, heading halfway between theirs).
GroundPose stanceOf(const GroundPose& left_sole, const GroundPose& right_sole);
// Where a sole stands in a stance with this step width.
GroundPose soleInStance(const GroundPose& stance, FootSide side, double step_width);

// No steps when the feet already stand squared at the goal.
std::vector<PlannedStep> planTurnWalkTurn(const GroundPose& left_sole, const GroundPose& right_sole,
                                          const GroundPose& goal_stance, const WalkingLimits& limits);

}  // namespace behavior_nodes_plugins
