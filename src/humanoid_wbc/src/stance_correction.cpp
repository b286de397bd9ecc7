#include "humanoid_wbc/stance_correction.h"

#include <algorithm>
#include <cmath>

#include "humanoid_wbc/floor_pose.h"

namespace humanoid_wbc {

SoleError soleError(const Eigen::Isometry3d& target, const Eigen::Isometry3d& measured) {
  SoleError error;
  error.position = (measured.translation() - target.translation()).head<2>().norm();
  error.yaw_deg = std::abs(std::remainder(yawOf(measured) - yawOf(target), 2 * M_PI)) * 180.0 / M_PI;
  return error;
}

void StanceCorrection::start(const std::string& command_id,
                             const std::array<std::optional<Eigen::Isometry3d>, 2>& targets) {
  command_id_ = parameters_.max_steps > 0 ? command_id : std::string();
  targets_ = targets;
  stepped_ = {false, false};
  steps_taken_ = 0;
}

bool StanceCorrection::withinTolerance(const SoleError& error) const {
  return error.position <= parameters_.position_tolerance && error.yaw_deg <= parameters_.yaw_tolerance_deg;
}

SoleError worstSoleError(const std::array<std::optional<Eigen::Isometry3d>, 2>& targets,
                         const std::array<Eigen::Isometry3d, 2>& measured) {
  SoleError worst;
  for (int side = 0; side < 2; ++side) {
    if (!targets[side]) continue;
    const SoleError error = soleError(*targets[side], measured[side]);
    worst.position = std::max(worst.position, error.position);
    worst.yaw_deg = std::max(worst.yaw_deg, error.yaw_deg);
  }
  return worst;
}

std::optional<PlannedFootstep> StanceCorrection::next(const std::array<Eigen::Isometry3d, 2>& measured,
                                                      int skip_side) const {
  if (!active()) return std::nullopt;
  // The foot furthest out of tolerance, in units of the tolerances.
  int side = -1;
  double worst = 0.0;
  for (int s = 0; s < 2; ++s) {
    if (!targets_[s] || s == skip_side) continue;
    const SoleError error = soleError(*targets_[s], measured[s]);
    if (withinTolerance(error)) continue;
    const double badness =
        std::max(error.position / parameters_.position_tolerance, error.yaw_deg / parameters_.yaw_tolerance_deg);
    if (badness > worst) {
      worst = badness;
      side = s;
    }
  }
  if (side < 0 || steps_taken_ >= parameters_.max_steps) return std::nullopt;
  const Eigen::Isometry3d& target = *targets_[side];
  Eigen::Vector3d aim_position = target.translation();
  double aim_yaw = yawOf(target);
  if (stepped_[side]) {
    // Aim where the last correction aimed, moved by what it missed by (bounded).
    Eigen::Vector2d past = aims_[side].translation().head<2>() - target.translation().head<2>() +
                           (target.translation() - measured[side].translation()).head<2>();
    const double max_offset = parameters_.max_aim_offset;
    if (past.norm() > max_offset) past *= max_offset / past.norm();
    const double max_yaw = parameters_.max_aim_offset_yaw_deg * M_PI / 180.0;
    const double past_yaw = std::clamp(std::remainder(yawOf(aims_[side]) - yawOf(target), 2 * M_PI) +
                                           std::remainder(yawOf(target) - yawOf(measured[side]), 2 * M_PI),
                                       -max_yaw, max_yaw);
    aim_position.head<2>() += past;
    aim_yaw += past_yaw;
  }
  PlannedFootstep step;
  step.side = static_cast<FootSide>(side);
  step.sole_pose = floorPose(aim_position, aim_yaw);
  step.command_id = command_id_;
  return step;
}

void StanceCorrection::accept(const PlannedFootstep& step) {
  const int side = static_cast<int>(step.side);
  aims_[side] = step.sole_pose;
  stepped_[side] = true;
  ++steps_taken_;
}

}  // namespace humanoid_wbc
