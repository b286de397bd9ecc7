#include "humanoid_wbc/whole_body_ik.h"

#include <algorithm>

namespace humanoid_wbc {

WholeBodyIk::WholeBodyIk(RobotModel* model, const IkSettings& settings) : model_(model), settings_(settings) {}

IkTaskError WholeBodyIk::taskError(const RobotModel& model, const IkTask& task, Eigen::Matrix<double, 6, 1>* residual) {
  residual->setZero();
  IkTaskError error;
  if (task.link < 0) {
    residual->head<3>() = task.target.translation() - model.com();
  } else {
    const Eigen::Isometry3d pose = model.linkPose(task.link);
    residual->head<3>() = task.target.translation() - pose.translation();
    const Eigen::AngleAxisd rotation(task.target.linear() * pose.linear().transpose());
    residual->tail<3>() = rotation.angle() * rotation.axis();
    if (task.orientation_weight.maxCoeff() > 0) error.orientation = rotation.angle();
  }
  error.position = residual->head<3>().cwiseProduct((task.position_weight.array() > 0).cast<double>().matrix()).norm();
  return error;
}

std::vector<IkTaskError> WholeBodyIk::solve(const std::vector<IkTask>& tasks, const std::vector<bool>& fixed,
                                            const Eigen::VectorXd& fixed_position, const Eigen::VectorXd& posture,
                                            double dt, Eigen::Isometry3d* base_pose, Eigen::VectorXd* q) {
  const int n = model_->jointCount();
  const int dofs = model_->dofCount();
  std::vector<IkTaskError> errors(tasks.size());
  Eigen::Matrix<double, 6, 1> residual;
  Eigen::VectorXd step(dofs);
  for (int iteration = 0; iteration < settings_.iterations; ++iteration) {
    model_->update(*base_pose, *q);
    hessian_.setZero(dofs, dofs);
    gradient_.setZero(dofs);
    for (size_t t = 0; t < tasks.size(); ++t) {
      const IkTask& task = tasks[t];
      const IkTaskError error = taskError(*model_, task, &residual);
      if (iteration == 0) errors[t] = error;
      // Large errors are approached in bounded steps: the linearization holds only nearby.
      residual *= settings_.task_gain;
      const double position_norm = residual.head<3>().norm();
      if (position_norm > settings_.max_position_step)
        residual.head<3>() *= settings_.max_position_step / position_norm;
      const double orientation_norm = residual.tail<3>().norm();
      if (orientation_norm > settings_.max_orientation_step)
        residual.tail<3>() *= settings_.max_orientation_step / orientation_norm;
      Eigen::Matrix<double, 6, 1> weight;
      weight << task.position_weight, task.orientation_weight;
      if (task.link < 0) {
        model_->comJacobian(&jacobian_);
        weight.tail<3>().setZero();
        jacobian_.conservativeResize(6, dofs);
        jacobian_.bottomRows<3>().setZero();
      } else {
        model_->linkJacobian(task.link, &jacobian_);
      }
      for (int r = 0; r < 6; ++r) {
        if (weight(r) <= 0) continue;
        const auto row = jacobian_.row(r);
        hessian_.noalias() += weight(r) * row.transpose() * row;
        gradient_.noalias() += weight(r) * residual(r) * row.transpose();
      }
    }
    hessian_.diagonal().array() += settings_.damping;
    for (int j = 0; j < n; ++j) {
      hessian_(6 + j, 6 + j) += settings_.posture_weight;
      gradient_(6 + j) += settings_.posture_weight * (posture(j) - (*q)(j));
    }

    // Bounds on this step: joint range and joint speed.
    std::vector<int> state(dofs, 0);  // 0 free, 1 fixed at the value in step
    step.setZero();
    for (int j = 0; j < n; ++j) {
      const double speed = model_->velocityLimits()(j) * dt;
      const double lo = std::max(model_->lowerLimits()(j) - (*q)(j), -speed);
      const double hi = std::min(model_->upperLimits()(j) - (*q)(j), speed);
      if (fixed[j]) {
        state[6 + j] = 1;
        step(6 + j) = std::clamp(fixed_position(j) - (*q)(j), std::min(lo, 0.0), std::max(hi, 0.0));
      }
    }
    for (int pass = 0; pass < settings_.max_active_set_passes; ++pass) {
      std::vector<int> free;
      for (int i = 0; i < dofs; ++i)
        if (!state[i]) free.push_back(i);
      const int m = static_cast<int>(free.size());
      Eigen::MatrixXd reduced(m, m);
      Eigen::VectorXd rhs(m);
      for (int a = 0; a < m; ++a) {
        rhs(a) = gradient_(free[a]);
        for (int b = 0; b < m; ++b) reduced(a, b) = hessian_(free[a], free[b]);
        for (int c = 0; c < dofs; ++c)
          if (state[c]) rhs(a) -= hessian_(free[a], c) * step(c);
      }
      const Eigen::VectorXd solution = reduced.ldlt().solve(rhs);
      bool violated = false;
      for (int a = 0; a < m; ++a) {
        const int i = free[a];
        step(i) = solution(a);
        if (i < 6) continue;
        const int j = i - 6;
        const double speed = model_->velocityLimits()(j) * dt;
        const double lo = std::min(std::max(model_->lowerLimits()(j) - (*q)(j), -speed), 0.0);
        const double hi = std::max(std::min(model_->upperLimits()(j) - (*q)(j), speed), 0.0);
        if (step(i) < lo || step(i) > hi) {
          step(i) = std::clamp(step(i), lo, hi);
          state[i] = 1;
          violated = true;
        }
      }
      if (!violated) break;
    }
    RobotModel::integrate(step, 1.0, base_pose, q);
  }
  return errors;
}

}  // namespace humanoid_wbc
