#include "humanoid_wbc/walking_posture.h"

#include <algorithm>

#include "humanoid_wbc/motion_interpolation.h"

namespace humanoid_wbc {

WalkingPosture::WalkingPosture(double control_period, double pelvis_drop, double blend_time)
    : step_(control_period / std::max(blend_time, 1e-3)), pelvis_drop_(pelvis_drop) {}

void WalkingPosture::update(bool plans_running) {
  blend_ = std::clamp(blend_ + (plans_running ? step_ : -step_), 0.0, 1.0);
}

double WalkingPosture::pelvisDrop() const { return minimumJerk(blend_) * pelvis_drop_; }

}  // namespace humanoid_wbc
