#include "message_conversion.h"

#include <tf2_eigen/tf2_eigen.h>

namespace humanoid_wbc {

std::string fromMessage(const behavior_msgs::BodyPartCommand& msg, PartCommand* command) {
  if (!bodyPartFromIndex(msg.part, &command->part))
    return "command '" + msg.command_id + "': unknown part " + std::to_string(msg.part);
  if (msg.mode > behavior_msgs::BodyPartCommand::HOLD)
    return "command '" + msg.command_id + "': unknown mode " + std::to_string(msg.mode);
  if (msg.queue_mode > behavior_msgs::BodyPartCommand::QUEUE)
    return "command '" + msg.command_id + "': unknown queue_mode " + std::to_string(msg.queue_mode);
  command->id = msg.command_id;
  command->mode = static_cast<CommandMode>(msg.mode);
  command->queue = msg.queue_mode == behavior_msgs::BodyPartCommand::QUEUE;
  command->joint_positions = msg.joint_positions;
  for (const auto& waypoint : msg.waypoints) {
    FramePose pose;
    pose.frame_id = waypoint.header.frame_id;
    const auto& q = waypoint.pose.orientation;
    if (q.x == 0 && q.y == 0 && q.z == 0 && q.w == 0)
      return "command '" + msg.command_id + "': a waypoint has a zero quaternion";
    tf2::fromMsg(waypoint.pose, pose.pose);
    pose.pose.linear() = Eigen::Quaterniond(pose.pose.linear()).normalized().toRotationMatrix();
    command->waypoints.push_back(pose);
  }
  command->waypoint_times = msg.waypoint_times;
  command->duration = msg.duration;
  command->hold_pose_in_world = msg.hold_pose_in_world;
  command->position_weight = msg.position_weight;
  command->orientation_weight = msg.orientation_weight;
  command->position_tolerance = msg.position_tolerance;
  command->orientation_tolerance_deg = msg.orientation_tolerance_deg;
  return validateCommand(*command);
}

std::string fromMessage(const behavior_msgs::FootstepPlan& msg, const FrameResolver& resolver,
                        std::vector<PlannedFootstep>* steps) {
  if (msg.command_id.empty()) return "footstep plan without command_id";
  if (msg.queue_mode > behavior_msgs::FootstepPlan::QUEUE)
    return "footstep plan '" + msg.command_id + "': unknown queue_mode " + std::to_string(msg.queue_mode);
  for (size_t i = 0; i < msg.footsteps.size(); ++i) {
    const behavior_msgs::Footstep& footstep = msg.footsteps[i];
    const std::string which = "footstep plan '" + msg.command_id + "' step " + std::to_string(i) + ": ";
    if (footstep.side > behavior_msgs::Footstep::RIGHT) return which + "unknown side " + std::to_string(footstep.side);
    FramePose pose;
    pose.frame_id = footstep.sole_pose.header.frame_id;
    const auto& q = footstep.sole_pose.pose.orientation;
    if (q.x == 0 && q.y == 0 && q.z == 0 && q.w == 0) return which + "zero quaternion";
    tf2::fromMsg(footstep.sole_pose.pose, pose.pose);
    pose.pose.linear() = Eigen::Quaterniond(pose.pose.linear()).normalized().toRotationMatrix();
    PlannedFootstep step;
    std::string error;
    if (!resolver(pose, &step.sole_pose, &error)) return which + error;
    step.side = footstep.side == behavior_msgs::Footstep::LEFT ? FootSide::Left : FootSide::Right;
    step.swing_duration = footstep.swing_duration;
    step.transfer_duration = footstep.transfer_duration;
    step.swing_height = footstep.swing_height;
    step.command_id = msg.command_id;
    steps->push_back(step);
  }
  return "";
}

behavior_msgs::WalkingLimits walkingLimits(const ControllerParameters& parameters) {
  const WalkingParameters& w = parameters.walking;
  behavior_msgs::WalkingLimits msg;
  msg.max_step_length = w.max_step_length;
  msg.planned_step_length = parameters.planned_step_length;
  msg.max_step_width = w.max_step_width;
  msg.min_step_width = w.min_step_width;
  msg.nominal_step_width = w.nominal_step_width;
  msg.max_step_yaw_deg = w.max_step_yaw_deg;
  msg.default_swing_duration = w.default_swing_duration;
  msg.default_transfer_duration = w.default_transfer_duration;
  msg.leg_weight_shift_time = parameters.leg_weight_shift_time;
  return msg;
}

void measuredJoints(const sensor_msgs::JointState& state, const RobotModel& model, std::vector<int>* state_to_model,
                    MeasuredState* measured) {
  if (state_to_model->size() != state.name.size()) {
    state_to_model->clear();
    for (const std::string& name : state.name) state_to_model->push_back(model.jointIndex(name));
  }
  measured->time = state.header.stamp.toSec();
  measured->q = Eigen::VectorXd::Zero(model.jointCount());
  measured->qd = Eigen::VectorXd::Zero(model.jointCount());
  measured->effort.resize(0);
  if (state.effort.size() == state.name.size()) measured->effort = Eigen::VectorXd::Zero(model.jointCount());
  for (size_t i = 0; i < state.name.size(); ++i) {
    const int j = (*state_to_model)[i];
    if (j < 0) continue;
    if (i < state.position.size()) measured->q(j) = state.position[i];
    if (i < state.velocity.size()) measured->qd(j) = state.velocity[i];
    if (measured->effort.size() > 0) measured->effort(j) = state.effort[i];
  }
}

}  // namespace humanoid_wbc
