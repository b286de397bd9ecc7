#include "humanoid_wbc/swing_aim.h"

#include <algorithm>
#include <cmath>

#include "humanoid_wbc/floor_pose.h"
#include "humanoid_wbc/motion_interpolation.h"

namespace humanoid_wbc {

SoleOffset SoleOffset::between(const Eigen::Isometry3d& plan, const Eigen::Isometry3d& model) {
  SoleOffset offset;
  offset.shift = (model.translation() - plan.translation()).head<2>();
  offset.yaw = std::remainder(yawOf(model) - yawOf(plan), 2 * M_PI);
  return offset;
}

SoleOffset SoleOffset::interpolated(const SoleOffset& from, const SoleOffset& to, double s) {
  return {from.shift + s * (to.shift - from.shift), from.yaw + s * std::remainder(to.yaw - from.yaw, 2 * M_PI)};
}

Eigen::Isometry3d SoleOffset::applyTo(const Eigen::Isometry3d& sole) const {
  Eigen::Isometry3d out = sole;
  out.translation().head<2>() += shift;
  out.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * sole.linear();
  return out;
}

void SwingAim::initialize(const std::array<Eigen::Isometry3d, 2>& soles) {
  for (int side = 0; side < 2; ++side) sole_reference_[side] = soles[side];
}

void SwingAim::clearOffsets() {
  for (int side = 0; side < 2; ++side) offset_[side] = swing_start_offset_[side] = SoleOffset{};
}

void SwingAim::update(double now, const WalkingReference& reference,
                      const std::array<Eigen::Isometry3d, 2>& measured_soles) {
  // Stance feet first: a swing foot aims from the stance foot's reference.
  for (int side = 0; side < 2; ++side)
    if (reference.in_contact[side]) aim(side, true, now, reference, measured_soles);
  for (int side = 0; side < 2; ++side)
    if (!reference.in_contact[side]) aim(side, false, now, reference, measured_soles);
}

void SwingAim::aim(int side, bool in_contact, double now, const WalkingReference& reference,
                   const std::array<Eigen::Isometry3d, 2>& measured_soles) {
  const Eigen::Isometry3d& plan = reference.sole[side];
  const int stance = 1 - side;
  if (!in_contact && contact_[side]) {
    swing_since_[side] = now;
    swing_start_offset_[side] = offset_[side];
    // Taken once at lift-off, when the stance foot carries the weight: following it live would
    // make the swing foot chase every rock of the stance foot on its edges.
    stance_to_model_[side] = sole_reference_[stance] * measured_soles[stance].inverse();
  }
  contact_[side] = in_contact;
  if (!in_contact && from_measured_stance_ && reference.in_contact[stance]) {
    const SoleOffset target = SoleOffset::between(plan, stance_to_model_[side] * plan);
    const double s = blend_time_ > 0 ? std::clamp((now - swing_since_[side]) / blend_time_, 0.0, 1.0) : 1.0;
    offset_[side] = SoleOffset::interpolated(swing_start_offset_[side], target, minimumJerk(s));
  }
  sole_reference_[side] = offset_[side].applyTo(plan);
}

Eigen::Vector2d SwingAim::comShift(double left_share) const {
  return left_share * offset_[0].shift + (1.0 - left_share) * offset_[1].shift;
}

}  // namespace humanoid_wbc
