#pragma once
// A screw motion of the palm about an axis in the world: at fraction s of the motion the palm is
// turned s * rotation about the axis and slid s * translation along it, which traces a helix
// (an arc when translation is 0). Waypoints are spaced so consecutive ones differ by at most
// max_step_angle and max_step_distance, and timed uniformly so neither the palm's speed along
// the helix nor the turning speed exceeds its limit.

#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace behavior_nodes_plugins {

struct ScrewMotion {
  Eigen::Vector3d axis_point = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis_direction = Eigen::Vector3d::UnitX();  // normalized by the planner
  double translation = 0.0;                                   // m along the axis
  double rotation = 0.0;                                      // rad about the axis, right-handed
  double max_linear_speed = 0.1;                              // m/s of the palm along the helix
  double max_angular_speed = 0.5;                             // rad/s
};

struct TimedWaypoints {
  std::vector<Eigen::Isometry3d> poses;  // excluding the start pose
  std::vector<double> times;             // s from the start, increasing
  double duration() const { return times.empty() ? 0.0 : times.back(); }
};

// The axis is the x axis of axis_pose (in the world).
ScrewMotion screwAboutPoseX(const Eigen::Isometry3d& axis_pose, double translation, double rotation,
                            double max_linear_speed, double max_angular_speed);

// Empty error on success. Fails for a zero motion or non-positive speed limits.
std::string planScrewHelix(const Eigen::Isometry3d& start_pose, const ScrewMotion& motion, TimedWaypoints& out,
                           double max_step_angle = 0.0873 /* 5 deg */, double max_step_distance = 0.02);

// The palm pose at fraction s of the motion.
Eigen::Isometry3d screwPoseAt(const Eigen::Isometry3d& start_pose, const ScrewMotion& motion, double s);

}  // namespace behavior_nodes_plugins
