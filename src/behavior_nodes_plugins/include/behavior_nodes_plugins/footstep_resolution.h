#pragma once
// Authored walk goals and footsteps are relative to the walk's parentFrame; the controller gets
// them in the world frame, resolved once when the walk starts.

#include <vector>

#include <Eigen/Geometry>

#include "behavior_nodes_plugins/footstep_row.h"
#include "behavior_nodes_plugins/turn_walk_turn_planner.h"

namespace behavior_nodes_plugins {

struct WorldFootstep {
  FootSide side = FootSide::Left;
  Eigen::Isometry3d sole_in_world = Eigen::Isometry3d::Identity();
};

// Each row's sole pose (x, y, z, yawDeg in the parent frame) in the world.
std::vector<WorldFootstep> resolveFootsteps(const Eigen::Isometry3d& parent_in_world,
                                            const std::vector<FootstepRow>& rows);

// The goal stance (x, y, yawDeg in the parent frame) on the world's ground plane: its position and
// the heading of its x axis, so a tilted parent frame still gives a level stance.
GroundPose resolveGoalStance(const Eigen::Isometry3d& parent_in_world, double x, double y, double yaw_deg);

// A ground pose at height z as a world pose.
Eigen::Isometry3d groundPoseToWorld(const GroundPose& pose, double z);
// The ground pose under a world pose (position x, y and heading).
GroundPose groundPoseOf(const Eigen::Isometry3d& pose);

}  // namespace behavior_nodes_plugins
