#include "wbc_parameters.h"

#include <ros/console.h>
#include <xmlrpcpp/XmlRpcValue.h>

namespace humanoid_wbc {
namespace {

double number(const XmlRpc::XmlRpcValue& value) {
  if (value.getType() == XmlRpc::XmlRpcValue::TypeInt) return static_cast<int>(value);
  return static_cast<double>(value);
}

// A list of {match, kp, kd}; false when the parameter is missing or not a list.
bool readGains(const ros::NodeHandle& pnh, const std::string& name, std::vector<JointGains>* out) {
  XmlRpc::XmlRpcValue gains;
  if (!pnh.getParam(name, gains) || gains.getType() != XmlRpc::XmlRpcValue::TypeArray) return false;
  for (int i = 0; i < gains.size(); ++i) {
    JointGains entry;
    entry.match = static_cast<std::string>(gains[i]["match"]);
    entry.kp = number(gains[i]["kp"]);
    entry.kd = number(gains[i]["kd"]);
    out->push_back(entry);
  }
  return true;
}

}  // namespace

ControllerParameters loadControllerParameters(const ros::NodeHandle& pnh) {
  ControllerParameters p;
  pnh.param("control_period", p.control_period, p.control_period);
  pnh.param("gravity_compensation", p.gravity_compensation, p.gravity_compensation);
  pnh.param("floor_force_acceleration", p.floor_force_acceleration, p.floor_force_acceleration);
  pnh.param("velocity_feedforward", p.velocity_feedforward, p.velocity_feedforward);
  pnh.param("swing_inertia_feedforward/share", p.swing_inertia_feedforward, p.swing_inertia_feedforward);
  pnh.param("swing_inertia_feedforward/filter", p.acceleration_filter, p.acceleration_filter);
  pnh.param("ankle_sway_damping", p.ankle_sway_damping, p.ankle_sway_damping);
  pnh.param("com_feedback/gain", p.com_feedback_gain, p.com_feedback_gain);
  pnh.param("com_feedback/damping", p.com_feedback_damping, p.com_feedback_damping);
  pnh.param("com_feedback/max", p.max_com_feedback, p.max_com_feedback);
  pnh.param("swing_aim/from_measured_stance", p.aim_from_measured_stance, p.aim_from_measured_stance);
  pnh.param("swing_aim/blend_time", p.aim_blend_time, p.aim_blend_time);
  pnh.param("walking_posture/pelvis_drop", p.walking_pelvis_drop, p.walking_pelvis_drop);
  pnh.param("walking_posture/blend_time", p.walking_posture_time, p.walking_posture_time);
  StanceCorrectionParameters& correction = p.stance_correction;
  pnh.param("stance_correction/max_steps", correction.max_steps, correction.max_steps);
  pnh.param("stance_correction/position_tolerance", correction.position_tolerance, correction.position_tolerance);
  pnh.param("stance_correction/yaw_tolerance_deg", correction.yaw_tolerance_deg, correction.yaw_tolerance_deg);
  pnh.param("stance_correction/max_aim_offset", correction.max_aim_offset, correction.max_aim_offset);
  pnh.param("stance_correction/max_aim_offset_yaw_deg", correction.max_aim_offset_yaw_deg,
            correction.max_aim_offset_yaw_deg);
  pnh.param("fall/pelvis_height", p.fall_pelvis_height, p.fall_pelvis_height);
  pnh.param("fall/tilt_deg", p.fall_tilt_deg, p.fall_tilt_deg);
  pnh.param("leg_weight_shift_time", p.leg_weight_shift_time, p.leg_weight_shift_time);
  pnh.param("arm_compliance/max_joint_error", p.arm_max_joint_error, p.arm_max_joint_error);
  pnh.param("arm_compliance/max_goal_lead", p.arm_max_goal_lead, p.arm_max_goal_lead);
  pnh.param("hand_force_compensation/share", p.hand_force_compensation, p.hand_force_compensation);
  pnh.param("hand_force_compensation/deadband", p.hand_force_deadband, p.hand_force_deadband);
  pnh.param("hand_force_compensation/filter", p.hand_force_filter, p.hand_force_filter);
  pnh.param("hand_force_compensation/max", p.max_hand_force_offset, p.max_hand_force_offset);
  if (!readGains(pnh, "gains", &p.gains)) ROS_WARN("wbc: ~gains missing; every joint gets zero gains");
  readGains(pnh, "walking_gains", &p.walking_gains);
  XmlRpc::XmlRpcValue home;
  if (pnh.getParam("home_pose", home) && home.getType() == XmlRpc::XmlRpcValue::TypeStruct)
    for (auto& [name, value] : home) p.home_pose[name] = number(value);
  pnh.param("ik/damping", p.ik.damping, p.ik.damping);
  pnh.param("ik/posture_weight", p.ik.posture_weight, p.ik.posture_weight);
  pnh.param("ik/iterations", p.ik.iterations, p.ik.iterations);
  pnh.param("ik/task_gain", p.ik.task_gain, p.ik.task_gain);
  pnh.param("weights/sole", p.sole_weight, p.sole_weight);
  pnh.param("weights/sole_orientation", p.sole_orientation_weight, p.sole_orientation_weight);
  pnh.param("weights/com", p.com_weight, p.com_weight);
  pnh.param("weights/pelvis_height", p.pelvis_height_weight, p.pelvis_height_weight);
  pnh.param("weights/pelvis_orientation", p.pelvis_orientation_weight, p.pelvis_orientation_weight);
  for (int part = 0; part < kBodyPartCount; ++part) {
    std::string name = bodyPartInfo(static_cast<BodyPart>(part)).name;
    for (char& c : name) c = static_cast<char>(std::tolower(c));
    pnh.param("weights/" + name + "/position", p.part_weights[part].position, p.part_weights[part].position);
    pnh.param("weights/" + name + "/orientation", p.part_weights[part].orientation, p.part_weights[part].orientation);
  }
  pnh.param("tolerance/position", p.position_tolerance, p.position_tolerance);
  pnh.param("tolerance/orientation_deg", p.orientation_tolerance_deg, p.orientation_tolerance_deg);
  pnh.param("tolerance/joint_deg", p.joint_tolerance_deg, p.joint_tolerance_deg);
  pnh.param("tolerance/hand_joint_deg", p.hand_joint_tolerance_deg, p.hand_joint_tolerance_deg);
  pnh.param("settle_time", p.settle_time, p.settle_time);
  pnh.param("default_speed", p.default_speed, p.default_speed);
  pnh.param("min_duration", p.min_duration, p.min_duration);
  pnh.param("status_period", p.status_period, p.status_period);
  pnh.param("taskspace_integral_gain", p.taskspace_integral_gain, p.taskspace_integral_gain);
  pnh.param("max_taskspace_correction", p.max_taskspace_correction, p.max_taskspace_correction);
  pnh.param("com_velocity_filter", p.com_velocity_filter, p.com_velocity_filter);
  pnh.param("balance_enabled", p.balance_enabled, p.balance_enabled);

  WalkingParameters& w = p.walking;
  pnh.param("walking/com_height", w.com_height, w.com_height);
  pnh.param("walking/gravity", w.gravity, w.gravity);
  pnh.param("walking/default_swing_duration", w.default_swing_duration, w.default_swing_duration);
  pnh.param("walking/default_transfer_duration", w.default_transfer_duration, w.default_transfer_duration);
  pnh.param("walking/default_swing_height", w.default_swing_height, w.default_swing_height);
  pnh.param("walking/initial_transfer_duration", w.initial_transfer_duration, w.initial_transfer_duration);
  pnh.param("walking/final_transfer_duration", w.final_transfer_duration, w.final_transfer_duration);
  pnh.param("walking/preview_horizon", w.preview_horizon, w.preview_horizon);
  pnh.param("walking/nominal_step_width", w.nominal_step_width, w.nominal_step_width);
  pnh.param("walking/max_step_length", w.max_step_length, w.max_step_length);
  pnh.param("walking/max_step_width", w.max_step_width, w.max_step_width);
  pnh.param("walking/min_step_width", w.min_step_width, w.min_step_width);
  pnh.param("walking/max_step_yaw_deg", w.max_step_yaw_deg, w.max_step_yaw_deg);
  pnh.param("walking/max_step_height", w.max_step_height, w.max_step_height);
  pnh.param("walking/planned_step_length", p.planned_step_length, p.planned_step_length);

  BalanceStabilizerParameters& b = p.balance;
  pnh.param("balance/dcm_gain", b.dcm_gain, b.dcm_gain);
  pnh.param("balance/offset_leak", b.offset_leak, b.offset_leak);
  pnh.param("balance/max_com_offset", b.max_com_offset, b.max_com_offset);
  pnh.param("balance/max_zmp_offset", b.max_zmp_offset, b.max_zmp_offset);
  pnh.param("balance/zmp_margin", b.zmp_margin, b.zmp_margin);
  pnh.param("balance/sole_front", b.sole_front, b.sole_front);
  pnh.param("balance/sole_back", b.sole_back, b.sole_back);
  pnh.param("balance/sole_half_width", b.sole_half_width, b.sole_half_width);
  return p;
}

}  // namespace humanoid_wbc
