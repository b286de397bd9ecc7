#pragma once
// What the robot's balance looks like this tick, from the measured state: the CoM, its velocity
// and acceleration (filtered), the ZMP that CoM motion implies on the floor (cart-table model:
// p = c - (c_z - floor) / g * c''), the divergent component of motion (capture point c + c'/w),
// and each hand's external force estimated from the arm's measured joint torques (what the
// servos apply minus what holds the arm up against gravity, through the palm Jacobian:
// -pinv(J^T) (tau - g)). Pure math, no ROS: the controller updates it, the node publishes it
// (/wbc/balance) and the external-force compensation reads the hand forces.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "humanoid_wbc/robot_model.h"

namespace humanoid_wbc {

struct BalanceSample {
  double time = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero(), com_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d com_acceleration = Eigen::Vector3d::Zero();
  Eigen::Vector2d zmp = Eigen::Vector2d::Zero(), capture_point = Eigen::Vector2d::Zero();
  Eigen::Vector3d com_reference = Eigen::Vector3d::Zero();
  std::array<Eigen::Isometry3d, 2> soles = {Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()};
  std::array<bool, 2> in_contact = {true, true};
  std::array<Eigen::Vector3d, 2> hand_force = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};  // by side
  std::array<Eigen::Vector3d, 2> hand_position = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  Eigen::Vector2d com_offset = Eigen::Vector2d::Zero();  // the external-force compensation's CoM shift
  double pelvis_yaw = 0.0, pelvis_tilt_deg = 0.0;
};

class BalanceMonitor {
 public:
  // filter: s, time constant of the CoM acceleration and the hand forces.
  BalanceMonitor(const RobotModel& model, double control_period, double filter);

  // One tick. `measured` is updated to this tick; effort: the joints' measured torques (model
  // order; empty: no hand forces); com_velocity: the controller's filtered CoM velocity.
  void update(double time, const RobotModel& measured, const Eigen::VectorXd& effort,
              const Eigen::Vector3d& com_velocity, double floor_height);
  BalanceSample& sample() { return sample_; }
  const BalanceSample& sample() const { return sample_; }

  // The names of the values of flatten(), in order (comma-separated), and the values.
  static std::string labels();
  std::vector<double> flatten() const;

 private:
  double dt_, blend_;
  std::array<int, 2> palm_link_;
  std::array<std::vector<int>, 2> arm_joints_;
  Eigen::Vector3d previous_velocity_ = Eigen::Vector3d::Zero();
  bool first_ = true;
  BalanceSample sample_;
};

}  // namespace humanoid_wbc
