#pragma once
// Swing-foot trajectory from lift-off to touch-down: the foot rises and lands vertically with
// zero velocity and acceleration at both ends (quintic blends), travels horizontally and turns
// while it is up, and peaks swing_height above the higher of the two soles so it clears a step.

#include <Eigen/Geometry>

namespace humanoid_wbc {

class SwingTrajectory {
 public:
  SwingTrajectory() = default;
  SwingTrajectory(const Eigen::Isometry3d& lift_off, const Eigen::Isometry3d& touch_down, double duration,
                  double swing_height);

  Eigen::Isometry3d pose(double t) const;  // t in s since lift-off, clamped to [0, duration]
  // Linear then angular velocity, world frame.
  Eigen::Matrix<double, 6, 1> velocity(double t) const;

  double duration() const { return duration_; }
  double apexHeight() const { return apex_z_; }  // world z of the highest point
  const Eigen::Isometry3d& touchDown() const { return touch_down_; }

  // Fraction of the swing spent rising (or landing) before horizontal travel starts (or after it
  // ends), so the sole leaves and meets the ground vertically.
  static constexpr double kVerticalFraction = 0.12;

 private:
  Eigen::Isometry3d lift_off_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d touch_down_ = Eigen::Isometry3d::Identity();
  double duration_ = 1.0;
  double apex_z_ = 0.0;
  Eigen::Vector3d rotation_axis_ = Eigen::Vector3d::UnitZ();  // world frame
  double rotation_angle_ = 0.0;
};

// Quintic blend 10s^3 - 15s^4 + 6s^5 on s in [0, 1] (clamped), with its first and second
// derivatives with respect to s: zero slope and curvature at both ends.
struct Blend {
  double value, slope, curvature;
};
Blend quinticBlend(double s);

}  // namespace humanoid_wbc
