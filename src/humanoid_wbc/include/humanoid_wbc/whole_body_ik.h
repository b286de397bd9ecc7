#pragma once
// Whole-body inverse kinematics as one weighted least-squares problem per control tick: every
// task (link poses, center of mass) is a weighted residual, a small posture term and damping
// regularize it, and joint limits (position and speed) are hard bounds enforced by an active set:
// joints that would leave their range are fixed at the bound and the rest is solved again.
// The IK integrates its own desired configuration (floating base included); the robot's servos
// track the joint part of it.

#include <vector>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include "humanoid_wbc/robot_model.h"

namespace humanoid_wbc {

struct IkTask {
  int link = -1;                                              // -1: the center of mass (position only)
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();   // world
  Eigen::Vector3d position_weight = Eigen::Vector3d::Zero();  // per world axis
  Eigen::Vector3d orientation_weight = Eigen::Vector3d::Zero();
};

struct IkTaskError {
  double position = 0.0;     // m, weighted axes only
  double orientation = 0.0;  // rad, when any orientation weight is set
};

struct IkSettings {
  double damping = 1e-4;              // on every generalized velocity
  double task_gain = 0.5;             // share of each task's error corrected per iteration (< 1 avoids overshoot)
  double posture_weight = 1e-3;       // pulls free joints toward the posture reference
  double max_position_step = 0.02;    // m of task error handled per iteration
  double max_orientation_step = 0.1;  // rad
  int iterations = 1;                 // Gauss-Newton steps per tick
  int max_active_set_passes = 6;
};

class WholeBodyIk {
 public:
  WholeBodyIk(RobotModel* model, const IkSettings& settings);

  // Moves the desired configuration (base_pose, q) toward the tasks within dt of joint speed.
  // fixed[j]: joint j is driven to fixed_position(j) (jointspace commands), not solved for.
  // Returns the tasks' errors at the configuration it started from.
  std::vector<IkTaskError> solve(const std::vector<IkTask>& tasks, const std::vector<bool>& fixed,
                                 const Eigen::VectorXd& fixed_position, const Eigen::VectorXd& posture, double dt,
                                 Eigen::Isometry3d* base_pose, Eigen::VectorXd* q);

  // Task error at the model's current configuration (call model.update first).
  static IkTaskError taskError(const RobotModel& model, const IkTask& task, Eigen::Matrix<double, 6, 1>* residual);

 private:
  RobotModel* model_;
  IkSettings settings_;
  Eigen::MatrixXd jacobian_, hessian_;
  Eigen::VectorXd gradient_;
};

}  // namespace humanoid_wbc
