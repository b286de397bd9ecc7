#include "behavior_nodes_plugins/footstep_resolution.h"

#include "behavior_nodes_plugins/pose_math.h"

namespace behavior_nodes_plugins {

std::vector<WorldFootstep> resolveFootsteps(const Eigen::Isometry3d& parent_in_world,
                                            const std::vector<FootstepRow>& rows) {
  std::vector<WorldFootstep> steps;
  steps.reserve(rows.size());
  for (const FootstepRow& row : rows) {
    WorldFootstep step;
    step.side = row.side == "right" ? FootSide::Right : FootSide::Left;
    step.sole_in_world = parent_in_world * poseFromXyzRpyDeg(row.x, row.y, row.z, 0.0, 0.0, row.yawDeg);
    steps.push_back(step);
  }
  return steps;
}

GroundPose resolveGoalStance(const Eigen::Isometry3d& parent_in_world, double x, double y, double yaw_deg) {
  return groundPoseOf(parent_in_world * poseFromXyzRpyDeg(x, y, 0.0, 0.0, 0.0, yaw_deg));
}

Eigen::Isometry3d groundPoseToWorld(const GroundPose& pose, double z) {
  Eigen::Isometry3d world = Eigen::Isometry3d::Identity();
  world.translation() = Eigen::Vector3d(pose.x, pose.y, z);
  world.linear() = Eigen::AngleAxisd(pose.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return world;
}

GroundPose groundPoseOf(const Eigen::Isometry3d& pose) {
  return {pose.translation().x(), pose.translation().y(), headingOf(pose)};
}

}  // namespace behavior_nodes_plugins
