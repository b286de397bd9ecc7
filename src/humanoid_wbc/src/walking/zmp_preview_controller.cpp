#include "humanoid_wbc/zmp_preview_controller.h"

#include <cmath>
#include <stdexcept>

namespace humanoid_wbc {

namespace {

// Solves P = A'PA - A'PB (R + B'PB)^-1 B'PA + Q by fixed-point iteration; the augmented system
// is stabilizable and detectable, so the iteration converges from P = Q.
Eigen::Matrix4d solveRiccati(const Eigen::Matrix4d& a, const Eigen::Vector4d& b, const Eigen::Matrix4d& q, double r) {
  Eigen::Matrix4d p = q;
  for (int iteration = 0; iteration < 200000; ++iteration) {
    const double denominator = r + b.dot(p * b);
    const Eigen::RowVector4d pb_a = (b.transpose() * p * a);
    Eigen::Matrix4d next = a.transpose() * p * a - pb_a.transpose() * pb_a / denominator + q;
    next = 0.5 * (next + next.transpose());
    const double change = (next - p).norm();
    p = next;
    if (change <= 1e-13 * std::max(1.0, p.norm())) return p;
  }
  throw std::runtime_error("ZmpPreviewController: the Riccati iteration did not converge");
}

}  // namespace

ZmpPreviewController::ZmpPreviewController(double period, double com_height, double gravity, double horizon,
                                           const ZmpPreviewWeights& weights)
    : period_(period), h_over_g_(com_height / gravity) {
  if (!(period > 0.0) || !(com_height > 0.0) || !(gravity > 0.0) || !(horizon > period))
    throw std::invalid_argument(
        "ZmpPreviewController: period, com_height, gravity and horizon "
        "must be positive, and the horizon longer than the period");
  if (!(weights.zmp_error > 0.0) || !(weights.jerk > 0.0))
    throw std::invalid_argument("ZmpPreviewController: weights must be positive");
  const double t = period;
  a_ << 1, t, t * t / 2, 0, 1, t, 0, 0, 1;
  b_ << t * t * t / 6, t * t / 2, t;
  c_ << 1, 0, -h_over_g_;

  // Augmented with the integrated ZMP error (Katayama's incremental form).
  Eigen::Matrix4d a_aug = Eigen::Matrix4d::Zero();
  a_aug(0, 0) = 1.0;
  a_aug.block<1, 3>(0, 1) = c_ * a_;
  a_aug.block<3, 3>(1, 1) = a_;
  Eigen::Vector4d b_aug;
  b_aug << c_.dot(b_), b_;
  Eigen::Matrix4d q_aug = Eigen::Matrix4d::Zero();
  q_aug(0, 0) = weights.zmp_error;
  const double r = weights.jerk;

  const Eigen::Matrix4d p = solveRiccati(a_aug, b_aug, q_aug, r);
  const double denominator = r + b_aug.dot(p * b_aug);
  const Eigen::Vector4d unit_error = Eigen::Vector4d::UnitX();
  Eigen::Matrix<double, 4, 3> f_aug;
  f_aug.row(0) = c_ * a_;
  f_aug.block<3, 3>(1, 0) = a_;
  integral_gain_ = b_aug.dot(p * unit_error) / denominator;
  state_gain_ = (b_aug.transpose() * p * f_aug) / denominator;

  const Eigen::Matrix4d closed_loop = a_aug - b_aug * (b_aug.transpose() * p * a_aug) / denominator;
  const int length = static_cast<int>(std::lround(horizon / period));
  preview_gains_.resize(length);
  preview_gains_[0] = -integral_gain_;
  Eigen::Vector4d x = -closed_loop.transpose() * p * unit_error;
  for (int j = 1; j < length; ++j) {
    preview_gains_[j] = b_aug.dot(x) / denominator;
    x = closed_loop.transpose() * x;
  }
}

void ZmpPreviewController::reset(const Eigen::Vector2d& com) {
  state_.setZero();
  state_.row(0) = com.transpose();
  previous_state_ = state_;
  jerk_.setZero();
  previous_jerk_.setZero();
}

Eigen::Vector2d ZmpPreviewController::zmp() const { return (c_ * state_).transpose(); }

void ZmpPreviewController::computeJerk(const Eigen::Vector2d& zmp_now, const std::vector<Eigen::Vector2d>& preview) {
  if (static_cast<int>(preview.size()) < previewLength())
    throw std::invalid_argument("ZmpPreviewController: preview shorter than the horizon");
  // Incremental form (the one the gains are optimal for): the jerk changes by the feedback of
  // the ZMP error and the state increment, and by the previewed increments of the reference as
  // they are known now. Summing the law over time instead would be equivalent only while the
  // preview never changes; a new plan would then kick the CoM.
  const Eigen::Vector2d error = zmp() - zmp_now;
  Eigen::Vector2d feedforward = Eigen::Vector2d::Zero();
  const int length = previewLength();
  Eigen::Vector2d previous = zmp_now;
  for (int j = 0; j < length; ++j) {
    feedforward += preview_gains_[j] * (preview[j] - previous);
    previous = preview[j];
  }
  const Eigen::Vector2d increment =
      -integral_gain_ * error - (state_gain_ * (state_ - previous_state_)).transpose() - feedforward;
  jerk_ = previous_jerk_ + increment;
}

void ZmpPreviewController::advance() {
  previous_state_ = state_;
  previous_jerk_ = jerk_;
  state_ = a_ * state_ + b_ * jerk_.transpose();
}

void ZmpPreviewController::sample(double tau, Eigen::Vector2d& position, Eigen::Vector2d& velocity,
                                  Eigen::Vector2d& acceleration) const {
  const Eigen::Vector2d p0 = state_.row(0).transpose();
  const Eigen::Vector2d v0 = state_.row(1).transpose();
  const Eigen::Vector2d a0 = state_.row(2).transpose();
  position = p0 + v0 * tau + a0 * (tau * tau / 2) + jerk_ * (tau * tau * tau / 6);
  velocity = v0 + a0 * tau + jerk_ * (tau * tau / 2);
  acceleration = a0 + jerk_ * tau;
}

}  // namespace humanoid_wbc
