#pragma once
// Feasibility of a footstep plan against the robot's stepping limits. Each step is judged in the
// frame of the sole that supports the robot while it swings (the other foot, where the steps
// before it have put it).

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "humanoid_wbc/floor_pose.h"
#include "humanoid_wbc/walking_pattern_generator.h"

namespace humanoid_wbc {

const char* footSideName(FootSide side);
inline FootSide otherSide(FootSide side) { return side == FootSide::Left ? FootSide::Right : FootSide::Left; }

// Returns an empty string when every step is within the limits, otherwise why the first
// offending one is not (its index in steps, its side and the violated limit with both values).
// left_sole / right_sole: where the feet will be when the plan starts.
std::string checkFootstepPlan(const WalkingParameters& parameters, const Eigen::Isometry3d& left_sole,
                              const Eigen::Isometry3d& right_sole, const std::vector<PlannedFootstep>& steps);

}  // namespace humanoid_wbc
