#include "humanoid_wbc/walking_footstep_feasibility.h"

#include <cmath>
#include <sstream>

namespace humanoid_wbc {

namespace {

constexpr double kMinSwingDuration = 0.2;  // s; a faster swing cannot lift and land the foot
constexpr double kMaxSwingHeight = 0.3;    // m above the higher sole
constexpr double kRadToDeg = 180.0 / M_PI;
constexpr double kTolerance = 1e-9;  // a step planned exactly at a limit is within it

bool finite(const Eigen::Isometry3d& pose) { return pose.matrix().allFinite(); }

std::string describe(std::size_t index, FootSide side) {
  std::ostringstream out;
  out << "step " << index << " (" << footSideName(side) << ")";
  return out.str();
}

}  // namespace

const char* footSideName(FootSide side) { return side == FootSide::Left ? "left" : "right"; }

std::string checkFootstepPlan(const WalkingParameters& parameters, const Eigen::Isometry3d& left_sole,
                              const Eigen::Isometry3d& right_sole, const std::vector<PlannedFootstep>& steps) {
  if (steps.empty()) return "the plan has no footsteps";
  Eigen::Isometry3d soles[2] = {flattenedPose(left_sole), flattenedPose(right_sole)};
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const PlannedFootstep& step = steps[i];
    const std::string which = describe(i, step.side);
    std::ostringstream why;
    why.precision(3);
    if (step.side != FootSide::Left && step.side != FootSide::Right) return which + ": unknown foot side";
    if (!finite(step.sole_pose) || !std::isfinite(step.swing_duration) || !std::isfinite(step.transfer_duration) ||
        !std::isfinite(step.swing_height))
      return which + ": pose or timing is not a finite number";
    if (step.swing_duration > 0.0 && step.swing_duration < kMinSwingDuration) {
      why << which << ": swing_duration " << step.swing_duration << " s is below the minimum " << kMinSwingDuration
          << " s";
      return why.str();
    }
    if (step.swing_height > kMaxSwingHeight) {
      why << which << ": swing_height " << step.swing_height << " m exceeds " << kMaxSwingHeight << " m";
      return why.str();
    }
    const Eigen::Isometry3d target = flattenedPose(step.sole_pose);
    const Eigen::Isometry3d& stance = soles[static_cast<int>(otherSide(step.side))];
    const Eigen::Isometry3d relative = stance.inverse() * target;
    const double forward = relative.translation().x();
    // Lateral distance outward from the stance sole: to the left of the right foot, and so on.
    const double outward = step.side == FootSide::Left ? relative.translation().y() : -relative.translation().y();
    const double yaw_deg = std::abs(yawOf(relative)) * kRadToDeg;
    const double height = relative.translation().z();
    if (std::abs(forward) > parameters.max_step_length + kTolerance) {
      why << which << ": step too long, " << std::abs(forward) << " m along the stance sole exceeds max_step_length "
          << parameters.max_step_length << " m";
    } else if (outward < parameters.min_step_width - kTolerance) {
      why << which << ": step width " << outward << " m to the stance sole is below "
          << "min_step_width " << parameters.min_step_width << " m (the feet would collide or cross)";
    } else if (outward > parameters.max_step_width + kTolerance) {
      why << which << ": step width " << outward << " m to the stance sole exceeds max_step_width "
          << parameters.max_step_width << " m";
    } else if (yaw_deg > parameters.max_step_yaw_deg + kTolerance) {
      why << which << ": yaw " << yaw_deg << " deg relative to the stance sole exceeds "
          << "max_step_yaw_deg " << parameters.max_step_yaw_deg << " deg";
    } else if (std::abs(height) > parameters.max_step_height + kTolerance) {
      why << which << ": height change " << height << " m exceeds max_step_height " << parameters.max_step_height
          << " m";
    }
    if (!why.str().empty()) return why.str();
    soles[static_cast<int>(step.side)] = target;
  }
  return "";
}

}  // namespace humanoid_wbc
