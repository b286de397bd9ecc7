#include "humanoid_wbc/weight_shift.h"

#include <algorithm>

#include "humanoid_wbc/motion_interpolation.h"

namespace humanoid_wbc {

WeightShift::WeightShift(double control_period, double shift_time)
    : step_(control_period / std::max(shift_time, 1e-3)), shift_time_(std::max(shift_time, 1e-3)) {}

void WeightShift::update(int lifting, bool walking) {
  if (lifting >= 0 && !walking) {
    standing_side_ = 1 - lifting;
    shift_ = std::min(1.0, shift_ + step_);
  } else {
    shift_ = std::max(0.0, shift_ - step_);
  }
}

double WeightShift::timeLeft() const { return (1.0 - shift_) * shift_time_; }

void WeightShift::apply(const Eigen::Vector3d& standing_sole, Eigen::Vector3d* com_reference,
                        double* left_share) const {
  const double s = minimumJerk(shift_);
  com_reference->head<2>() += s * (standing_sole - *com_reference).head<2>();
  *left_share = (1 - s) * *left_share + s * (standing_side_ == 0 ? 1.0 : 0.0);
}

bool WeightShift::released(int side, bool lifted) {
  const bool put_down = lifted_[side] && !lifted;
  lifted_[side] = lifted;
  return put_down;
}

}  // namespace humanoid_wbc
