#pragma once
// The joint torques sent with the servo targets: gravity (the floor carrying the weight on the
// soles in contact, by their shares), ankle damping of the body's sway, and the swing legs'
// inertia along the model's motion. Pure math, no ROS.

#include <vector>

#include <Eigen/Dense>

#include "humanoid_wbc/controller_parameters.h"
#include "humanoid_wbc/robot_model.h"

namespace humanoid_wbc {

// What the feed-forward needs of the controller's references and the measured robot (world).
struct FeedForwardInput {
  double left_share = 0.5;  // the left foot's share of the weight
  bool in_contact[2] = {true, true};
  Eigen::Vector3d com_velocity_reference = Eigen::Vector3d::Zero();
  Eigen::Vector3d com_acceleration_reference = Eigen::Vector3d::Zero();
  Eigen::Vector3d measured_com = Eigen::Vector3d::Zero();
  Eigen::Vector3d measured_com_velocity = Eigen::Vector3d::Zero();
};

class FeedForward {
 public:
  FeedForward(const RobotModel& model, const ControllerParameters& parameters);

  // One tick: `desired` is the IK's model after its solve, `measured` the robot's. Keeps the swing
  // inertia's filtered link accelerations, so call it once per tick.
  Eigen::VectorXd torques(const RobotModel& desired, const RobotModel& measured, const FeedForwardInput& input);

 private:
  void addSwayDamping(const RobotModel& desired, const RobotModel& measured, const FeedForwardInput& input,
                      Eigen::VectorXd* effort) const;
  void addSwingInertia(const RobotModel& desired, const FeedForwardInput& input, Eigen::VectorXd* effort);

  const ControllerParameters& parameters_;
  std::vector<int> sole_link_;  // by FootSide
  std::vector<int> ankle_joints_[2], leg_joints_[2];
  // The model's link centers of mass, their filtered velocities and accelerations (world).
  std::vector<Eigen::Vector3d> link_com_, link_velocity_, link_acceleration_;
};

}  // namespace humanoid_wbc
