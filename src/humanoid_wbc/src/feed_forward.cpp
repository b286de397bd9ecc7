#include "humanoid_wbc/feed_forward.h"

#include <algorithm>
#include <string>
#include <utility>

namespace humanoid_wbc {

FeedForward::FeedForward(const RobotModel& model, const ControllerParameters& parameters) : parameters_(parameters) {
  sole_link_ = {model.linkIndex("left_sole_frame"), model.linkIndex("right_sole_frame")};
  for (int side = 0; side < 2; ++side) {
    const std::string prefix = side == 0 ? "left_" : "right_";
    for (const char* joint : {"ankle_pitch", "ankle_roll"}) {
      const int j = model.jointIndex(prefix + joint);
      if (j >= 0) ankle_joints_[side].push_back(j);
    }
    for (const std::string& joint : bodyPartInfo(legOf(side)).joints)
      if (model.jointIndex(joint) >= 0) leg_joints_[side].push_back(model.jointIndex(joint));
  }
}

Eigen::VectorXd FeedForward::torques(const RobotModel& desired, const RobotModel& measured,
                                     const FeedForwardInput& input) {
  Eigen::VectorXd effort = Eigen::VectorXd::Zero(desired.jointCount());
  if (parameters_.gravity_compensation) {
    // The floor pushes on the soles with the body's weight, plus (floor_force_acceleration) what
    // accelerates the CoM along the plan: while the CoM sways over the stance foot that force
    // leans, and its sideways part loads the hip rolls (about 20 N m).
    const Eigen::Vector3d floor_force =
        desired.mass() *
        (Eigen::Vector3d(0, 0, 9.81) + parameters_.floor_force_acceleration * input.com_acceleration_reference);
    std::vector<std::pair<int, Eigen::Vector3d>> forces;
    const double share[2] = {input.left_share, 1.0 - input.left_share};
    for (int side = 0; side < 2; ++side)
      if (input.in_contact[side] && share[side] > 0) forces.emplace_back(sole_link_[side], share[side] * floor_force);
    effort = desired.gravityTorques(forces);
    effort = effort.cwiseMax(-desired.effortLimits()).cwiseMin(desired.effortLimits());
  }
  addSwayDamping(desired, measured, input, &effort);
  addSwingInertia(desired, input, &effort);
  return effort;
}

void FeedForward::addSwayDamping(const RobotModel& desired, const RobotModel& measured, const FeedForwardInput& input,
                                 Eigen::VectorXd* effort) const {
  // The body sways on its ankles as an inverted pendulum. Damping it with the ankle servos' kd
  // would act on the light foot (unstable at the servo rate), so the damping torque comes from
  // the measured CoM instead: its rotation rate about each stance sole, relative to the plan.
  if (parameters_.ankle_sway_damping <= 0) return;
  const Eigen::Vector3d velocity_error = input.measured_com_velocity - input.com_velocity_reference;
  for (int side = 0; side < 2; ++side) {
    if (!input.in_contact[side]) continue;
    const Eigen::Vector3d r = input.measured_com - measured.linkPose(sole_link_[side]).translation();
    const Eigen::Vector3d sway_rate = r.cross(velocity_error) / std::max(r.squaredNorm(), 1e-3);
    for (int j : ankle_joints_[side]) {
      // Joint torque acts +tau on the foot, -tau on the body: tau = D (axis . rate) resists the sway.
      const double tau = parameters_.ankle_sway_damping * measured.jointAxis(j).dot(sway_rate);
      (*effort)(j) = std::clamp((*effort)(j) + tau, -desired.effortLimits()(j), desired.effortLimits()(j));
    }
  }
}

void FeedForward::addSwingInertia(const RobotModel& desired, const FeedForwardInput& input, Eigen::VectorXd* effort) {
  // The swing foot covers up to 0.5 m in half a second: without the torque that accelerates the
  // leg, the servos only push once they lag, and the foot lands behind its target.
  if (parameters_.swing_inertia_feedforward <= 0) return;
  const double dt = parameters_.control_period;
  const double blend = dt / (dt + parameters_.acceleration_filter);
  const int links = desired.linkCount();
  if (static_cast<int>(link_com_.size()) != links) {
    link_com_.resize(links);
    for (int l = 0; l < links; ++l) link_com_[l] = desired.linkCom(l);
    link_velocity_.assign(links, Eigen::Vector3d::Zero());
    link_acceleration_.assign(links, Eigen::Vector3d::Zero());
  }
  for (int l = 0; l < links; ++l) {
    const Eigen::Vector3d com = desired.linkCom(l);
    const Eigen::Vector3d velocity = link_velocity_[l] + blend * ((com - link_com_[l]) / dt - link_velocity_[l]);
    link_acceleration_[l] += blend * ((velocity - link_velocity_[l]) / dt - link_acceleration_[l]);
    link_velocity_[l] = velocity;
    link_com_[l] = com;
  }
  if (input.in_contact[0] && input.in_contact[1]) return;  // the accelerations above stay current
  const Eigen::VectorXd inertial = desired.inertialTorques(link_acceleration_);
  const Eigen::VectorXd& limit = desired.effortLimits();
  for (int side = 0; side < 2; ++side) {
    if (input.in_contact[side]) continue;
    for (int j : leg_joints_[side])
      (*effort)(j) =
          std::clamp((*effort)(j) + parameters_.swing_inertia_feedforward * inertial(j), -limit(j), limit(j));
  }
}

}  // namespace humanoid_wbc
