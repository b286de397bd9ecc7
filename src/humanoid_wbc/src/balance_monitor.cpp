#include "humanoid_wbc/balance_monitor.h"

#include <algorithm>
#include <cmath>

#include "humanoid_wbc/body_parts.h"

namespace humanoid_wbc {

namespace {
constexpr double kGravity = 9.81;
}  // namespace

BalanceMonitor::BalanceMonitor(const RobotModel& model, double control_period, double filter)
    : dt_(control_period), blend_(control_period / (control_period + std::max(filter, 1e-6))) {
  for (int side = 0; side < 2; ++side) {
    palm_link_[side] = model.linkIndex(side == 0 ? "left_palm_frame" : "right_palm_frame");
    for (const std::string& joint : bodyPartInfo(side == 0 ? BodyPart::LeftArm : BodyPart::RightArm).joints)
      if (model.jointIndex(joint) >= 0) arm_joints_[side].push_back(model.jointIndex(joint));
  }
}

void BalanceMonitor::update(double time, const RobotModel& measured, const Eigen::VectorXd& effort,
                            const Eigen::Vector3d& com_velocity, double floor_height) {
  BalanceSample& s = sample_;
  s.time = time;
  s.com = measured.com();
  if (first_) previous_velocity_ = com_velocity;
  first_ = false;
  s.com_acceleration += blend_ * ((com_velocity - previous_velocity_) / dt_ - s.com_acceleration);
  previous_velocity_ = com_velocity;
  s.com_velocity = com_velocity;
  const double height = std::max(s.com.z() - floor_height, 0.1);
  s.zmp = (s.com - height / kGravity * s.com_acceleration).head<2>();
  s.capture_point = (s.com + com_velocity / std::sqrt(kGravity / height)).head<2>();
  const Eigen::Matrix3d base = measured.basePose().linear();
  s.pelvis_yaw = std::atan2(base(1, 0), base(0, 0));
  s.pelvis_tilt_deg = std::acos(std::clamp(base(2, 2), -1.0, 1.0)) * 180.0 / M_PI;
  if (effort.size() != measured.jointCount()) return;
  const Eigen::VectorXd gravity = measured.gravityTorques({});  // the arms' joints carry only the arms
  Eigen::MatrixXd jacobian;
  for (int side = 0; side < 2; ++side) {
    if (palm_link_[side] < 0) continue;
    const std::vector<int>& joints = arm_joints_[side];
    measured.linkJacobian(palm_link_[side], &jacobian);
    Eigen::MatrixXd jt(joints.size(), 6);  // J^T over the arm's joints: tau = J^T (force, moment)
    Eigen::VectorXd tau(joints.size());
    for (size_t i = 0; i < joints.size(); ++i) {
      jt.row(i) = jacobian.col(6 + joints[i]).transpose();
      tau(i) = effort(joints[i]) - gravity(joints[i]);
    }
    // Damped least squares: near a stretched arm J^T loses rank.
    const Eigen::MatrixXd normal = jt.transpose() * jt + 1e-4 * Eigen::MatrixXd::Identity(6, 6);
    const Eigen::VectorXd wrench = -normal.ldlt().solve(jt.transpose() * tau);
    s.hand_force[side] += blend_ * (wrench.head<3>() - s.hand_force[side]);
    s.hand_position[side] = measured.linkPose(palm_link_[side]).translation();
  }
}

std::string BalanceMonitor::labels() {
  return "com_x,com_y,com_z,com_vx,com_vy,zmp_x,zmp_y,cp_x,cp_y,com_ref_x,com_ref_y,"
         "lsole_x,lsole_y,lsole_yaw,rsole_x,rsole_y,rsole_yaw,lcontact,rcontact,"
         "lhand_fx,lhand_fy,lhand_fz,rhand_fx,rhand_fy,rhand_fz,lhand_z,rhand_z,"
         "com_offset_x,com_offset_y,pelvis_yaw,pelvis_tilt_deg";
}

std::vector<double> BalanceMonitor::flatten() const {
  const BalanceSample& s = sample_;
  std::vector<double> v = {s.com.x(),           s.com.y(),           s.com.z(),          s.com_velocity.x(),
                           s.com_velocity.y(),  s.zmp.x(),           s.zmp.y(),          s.capture_point.x(),
                           s.capture_point.y(), s.com_reference.x(), s.com_reference.y()};
  for (int side = 0; side < 2; ++side) {
    const Eigen::Matrix3d r = s.soles[side].linear();
    v.insert(v.end(), {s.soles[side].translation().x(), s.soles[side].translation().y(), std::atan2(r(1, 0), r(0, 0))});
  }
  v.insert(v.end(), {s.in_contact[0] ? 1.0 : 0.0, s.in_contact[1] ? 1.0 : 0.0});
  for (int side = 0; side < 2; ++side)
    v.insert(v.end(), {s.hand_force[side].x(), s.hand_force[side].y(), s.hand_force[side].z()});
  v.insert(v.end(), {s.hand_position[0].z(), s.hand_position[1].z(), s.com_offset.x(), s.com_offset.y(), s.pelvis_yaw,
                     s.pelvis_tilt_deg});
  return v;
}

}  // namespace humanoid_wbc
