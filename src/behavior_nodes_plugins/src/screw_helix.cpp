#include "behavior_nodes_plugins/screw_helix.h"

#include <algorithm>
#include <cmath>

namespace behavior_nodes_plugins {

ScrewMotion screwAboutPoseX(const Eigen::Isometry3d& axis_pose, double translation, double rotation,
                            double max_linear_speed, double max_angular_speed) {
  ScrewMotion motion;
  motion.axis_point = axis_pose.translation();
  motion.axis_direction = axis_pose.linear().col(0);
  motion.translation = translation;
  motion.rotation = rotation;
  motion.max_linear_speed = max_linear_speed;
  motion.max_angular_speed = max_angular_speed;
  return motion;
}

Eigen::Isometry3d screwPoseAt(const Eigen::Isometry3d& start_pose, const ScrewMotion& motion, double s) {
  const Eigen::Vector3d axis = motion.axis_direction.normalized();
  // Rotate about the axis through axis_point, then slide along it.
  Eigen::Isometry3d screw = Eigen::Isometry3d::Identity();
  screw.translate(motion.axis_point + axis * (s * motion.translation));
  screw.rotate(Eigen::AngleAxisd(s * motion.rotation, axis));
  screw.translate(-motion.axis_point);
  return screw * start_pose;
}

std::string planScrewHelix(const Eigen::Isometry3d& start_pose, const ScrewMotion& motion, TimedWaypoints& out,
                           double max_step_angle, double max_step_distance) {
  out = TimedWaypoints{};
  if (motion.axis_direction.norm() < 1e-9) return "the screw axis has no direction";
  if (motion.max_linear_speed <= 0.0 || motion.max_angular_speed <= 0.0) return "the speed limits must be positive";
  const Eigen::Vector3d axis = motion.axis_direction.normalized();
  const Eigen::Vector3d offset = start_pose.translation() - motion.axis_point;
  const double radius = (offset - axis * axis.dot(offset)).norm();
  const double turn = std::abs(motion.rotation);
  // A helix is traversed at constant speed under a uniform parameter: its length is that of the
  // unrolled right triangle of arc and slide.
  const double length = std::hypot(radius * turn, motion.translation);
  if (turn < 1e-9 && std::abs(motion.translation) < 1e-9)
    return "the screw motion is empty (no rotation, no translation)";

  const double duration = std::max(length / motion.max_linear_speed, turn / motion.max_angular_speed);
  const int count = std::max({1, static_cast<int>(std::ceil(turn / max_step_angle - 1e-9)),
                              static_cast<int>(std::ceil(length / max_step_distance - 1e-9))});
  out.poses.reserve(count);
  out.times.reserve(count);
  for (int i = 1; i <= count; ++i) {
    const double s = static_cast<double>(i) / count;
    out.poses.push_back(screwPoseAt(start_pose, motion, s));
    out.times.push_back(duration * s);
  }
  return {};
}

}  // namespace behavior_nodes_plugins
