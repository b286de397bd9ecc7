#pragma once
// Where the IK puts the feet: each sole's reference, the walking plan's pose moved by the foot's
// offset on the floor, and whether the foot stands. The legs put the feet where the model has them
// relative to each other, not in the world: a stance foot that landed a little off (or slipped)
// would carry every later step with it. With aiming on, a swing foot's model pose is its plan seen
// from the real stance foot (model_swing = model_stance * real_stance^-1 * plan_swing), blended in
// over the swing; a foot keeps its offset while it stands, so the model never jumps. Pure math,
// no ROS.

#include <array>

#include <Eigen/Geometry>

#include "humanoid_wbc/walking_pattern_generator.h"

namespace humanoid_wbc {

// Where the model has a foot relative to its plan, on the floor: a shift in the world's x-y and a
// turn about the sole's own vertical axis (so blending it never swings the foot about some
// distant origin).
struct SoleOffset {
  Eigen::Vector2d shift = Eigen::Vector2d::Zero();
  double yaw = 0.0;
  Eigen::Isometry3d applyTo(const Eigen::Isometry3d& sole) const;
  static SoleOffset between(const Eigen::Isometry3d& plan, const Eigen::Isometry3d& model);
  // s of the way from `from` to `to` (yaw the short way round).
  static SoleOffset interpolated(const SoleOffset& from, const SoleOffset& to, double s);
};

class SwingAim {
 public:
  // from_measured_stance: aim swing feet from the real stance foot, blended in over blend_time (s).
  SwingAim(bool from_measured_stance, double blend_time)
      : from_measured_stance_(from_measured_stance), blend_time_(blend_time) {}

  // The feet stand on these soles (world), without offsets.
  void initialize(const std::array<Eigen::Isometry3d, 2>& soles);
  // One tick: the plan's sole poses and contacts, and the measured soles (world, flattened; the
  // stance foot's is taken at each lift-off).
  void update(double now, const WalkingReference& reference, const std::array<Eigen::Isometry3d, 2>& measured_soles);
  // The feet take the plan's poses as they are from now on (the walking restarts on them).
  void clearOffsets();

  const Eigen::Isometry3d& sole(int side) const { return sole_reference_[side]; }
  bool inContact(int side) const { return contact_[side]; }
  void liftOff(int side) { contact_[side] = false; }  // a foot a leg command holds up
  // The feet's offsets weighted by the share of the weight each carries (x-y): the CoM stays over
  // the soles where the model has them.
  Eigen::Vector2d comShift(double left_share) const;

 private:
  void aim(int side, bool in_contact, double now, const WalkingReference& reference,
           const std::array<Eigen::Isometry3d, 2>& measured_soles);

  bool from_measured_stance_;
  double blend_time_;
  Eigen::Isometry3d sole_reference_[2] = {Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()};
  bool contact_[2] = {true, true};
  double swing_since_[2] = {0, 0};
  SoleOffset offset_[2], swing_start_offset_[2];
  Eigen::Isometry3d stance_to_model_[2];  // of a swing foot: model stance * real stance^-1 at lift-off
};

}  // namespace humanoid_wbc
