#pragma once
// ZMP preview control of the cart-table model (Kajita et al. 2003), with integral action: the
// center of mass moves in x and y so that its ZMP p = c - (h/g) c_ddot follows a reference known
// over a preview horizon. Gains come from the discrete Riccati equation, solved once here.
// The controller runs at a coarse period; the jerk is constant over a period, so the state at
// any instant inside it is exact (sample()).

#include <vector>

#include <Eigen/Core>

namespace humanoid_wbc {

struct ZmpPreviewWeights {
  double zmp_error = 1.0;  // on the integrated ZMP tracking error
  double jerk = 1e-7;      // on the CoM jerk (input), relative to zmp_error
};

class ZmpPreviewController {
 public:
  using State = Eigen::Matrix<double, 3, 2>;  // rows: position, velocity, acceleration; cols: x, y

  ZmpPreviewController(double period, double com_height, double gravity, double horizon,
                       const ZmpPreviewWeights& weights = ZmpPreviewWeights());

  // At rest at com (x, y).
  void reset(const Eigen::Vector2d& com);

  // Chooses the jerk for the coming period from the reference now (zmp_now) and at the next
  // previewLength() periods (preview[j] at now + (j + 1) * period()).
  void computeJerk(const Eigen::Vector2d& zmp_now, const std::vector<Eigen::Vector2d>& preview);
  // Moves the state one period ahead with the chosen jerk.
  void advance();
  // Position, velocity and acceleration (x, y) tau seconds after the current period start.
  void sample(double tau, Eigen::Vector2d& position, Eigen::Vector2d& velocity, Eigen::Vector2d& acceleration) const;

  const State& state() const { return state_; }
  const Eigen::Vector2d& jerk() const { return jerk_; }
  Eigen::Vector2d zmp() const;  // of the current state
  int previewLength() const { return static_cast<int>(preview_gains_.size()); }
  double period() const { return period_; }
  // The gains, exposed for tests: integral, state, preview (by lookahead).
  double integralGain() const { return integral_gain_; }
  const Eigen::RowVector3d& stateGain() const { return state_gain_; }
  const std::vector<double>& previewGains() const { return preview_gains_; }

 private:
  double period_;
  double h_over_g_;
  Eigen::Matrix3d a_;
  Eigen::Vector3d b_;
  Eigen::RowVector3d c_;
  double integral_gain_ = 0.0;
  Eigen::RowVector3d state_gain_ = Eigen::RowVector3d::Zero();
  std::vector<double> preview_gains_;
  State state_ = State::Zero();
  Eigen::Vector2d jerk_ = Eigen::Vector2d::Zero();
  // The state and jerk of the previous period: the control law works on increments.
  State previous_state_ = State::Zero();
  Eigen::Vector2d previous_jerk_ = Eigen::Vector2d::Zero();
};

}  // namespace humanoid_wbc
