#include "humanoid_wbc/swing_trajectory.h"

#include <algorithm>
#include <stdexcept>

namespace humanoid_wbc {

Blend quinticBlend(double s) {
  if (s <= 0.0) return {0.0, 0.0, 0.0};
  if (s >= 1.0) return {1.0, 0.0, 0.0};
  const double s2 = s * s, s3 = s2 * s;
  return {s3 * (10.0 - 15.0 * s + 6.0 * s2), 30.0 * s2 * (1.0 - s) * (1.0 - s), 60.0 * s * (1.0 - s) * (1.0 - 2.0 * s)};
}

SwingTrajectory::SwingTrajectory(const Eigen::Isometry3d& lift_off, const Eigen::Isometry3d& touch_down,
                                 double duration, double swing_height)
    : lift_off_(lift_off), touch_down_(touch_down), duration_(duration) {
  if (!(duration > 0.0)) throw std::invalid_argument("SwingTrajectory: duration must be positive");
  apex_z_ = std::max(lift_off.translation().z(), touch_down.translation().z()) + swing_height;
  const Eigen::AngleAxisd turn(touch_down.linear() * lift_off.linear().transpose());
  rotation_axis_ = turn.axis();
  rotation_angle_ = turn.angle();
}

namespace {

// Horizontal travel and turning happen between the vertical lift-off and landing fractions.
Blend horizontalBlend(double t, double duration) {
  const double start = SwingTrajectory::kVerticalFraction * duration;
  const double span = duration - 2.0 * start;
  Blend b = quinticBlend((t - start) / span);
  b.slope /= span;
  b.curvature /= span * span;
  return b;
}

// Height: up from z0 to the apex in the first half, down to z1 in the second, both quintic.
Blend verticalProfile(double t, double duration, double z0, double apex, double z1) {
  const double half = duration / 2.0;
  const bool rising = t < half;
  const double from = rising ? z0 : apex, to = rising ? apex : z1;
  Blend b = quinticBlend((rising ? t : t - half) / half);
  return {from + (to - from) * b.value, (to - from) * b.slope / half, (to - from) * b.curvature / (half * half)};
}

}  // namespace

Eigen::Isometry3d SwingTrajectory::pose(double t) const {
  t = std::clamp(t, 0.0, duration_);
  if (t >= duration_) return touch_down_;
  const Blend h = horizontalBlend(t, duration_);
  const Blend v = verticalProfile(t, duration_, lift_off_.translation().z(), apex_z_, touch_down_.translation().z());
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation().head<2>() = lift_off_.translation().head<2>() +
                                 h.value * (touch_down_.translation().head<2>() - lift_off_.translation().head<2>());
  pose.translation().z() = v.value;
  pose.linear() = Eigen::AngleAxisd(h.value * rotation_angle_, rotation_axis_).toRotationMatrix() * lift_off_.linear();
  return pose;
}

Eigen::Matrix<double, 6, 1> SwingTrajectory::velocity(double t) const {
  Eigen::Matrix<double, 6, 1> twist = Eigen::Matrix<double, 6, 1>::Zero();
  if (t <= 0.0 || t >= duration_) return twist;
  const Blend h = horizontalBlend(t, duration_);
  const Blend v = verticalProfile(t, duration_, lift_off_.translation().z(), apex_z_, touch_down_.translation().z());
  twist.head<2>() = h.slope * (touch_down_.translation().head<2>() - lift_off_.translation().head<2>());
  twist(2) = v.slope;
  twist.tail<3>() = rotation_axis_ * (rotation_angle_ * h.slope);
  return twist;
}

}  // namespace humanoid_wbc
