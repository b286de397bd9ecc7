#include "command_building.h"

#include <tf2_eigen/tf2_eigen.h>

#include "behavior_nodes_plugins/joint_presets.h"
#include "behavior_nodes_plugins/pose_math.h"

namespace behavior_nodes_plugins {

std::string missingFrame(const RobotLink& link, const std::string& frame) {
  if (frame.empty()) return "no frame named";
  return link.frameProblem(frame);
}

std::string firstReason(std::initializer_list<std::string> reasons) {
  for (const auto& reason : reasons)
    if (!reason.empty()) return reason;
  return {};
}

std::string sideFrame(const std::string& side, const std::string& frame) { return side + "_" + frame; }

behavior_msgs::BodyPartCommand jointCommand(std::uint8_t part, const std::vector<double>& degrees, double duration,
                                            bool hold_pose_in_world) {
  behavior_msgs::BodyPartCommand command;
  command.part = part;
  command.mode = behavior_msgs::BodyPartCommand::JOINTSPACE;
  command.queue_mode = behavior_msgs::BodyPartCommand::OVERRIDE;
  command.joint_positions = degreesToRadians(degrees);
  command.duration = duration;
  command.hold_pose_in_world = hold_pose_in_world;
  return command;
}

behavior_msgs::BodyPartCommand poseCommand(std::uint8_t part, const Eigen::Isometry3d& pose_in_world, double duration,
                                           double position_tolerance, double orientation_tolerance_deg,
                                           bool hold_pose_in_world) {
  behavior_msgs::BodyPartCommand command;
  command.part = part;
  command.mode = behavior_msgs::BodyPartCommand::TASKSPACE;
  command.queue_mode = behavior_msgs::BodyPartCommand::OVERRIDE;
  geometry_msgs::PoseStamped goal;
  goal.header.frame_id = behavior_core::kWorldFrame;
  goal.pose = tf2::toMsg(pose_in_world);
  command.waypoints.push_back(goal);
  command.duration = duration;
  command.position_tolerance = position_tolerance;
  command.orientation_tolerance_deg = orientation_tolerance_deg;
  command.hold_pose_in_world = hold_pose_in_world;
  return command;
}

std::string orientationGoal(const RobotLink& link, const std::string& control_frame, const std::string& parent_frame,
                            double roll_deg, double pitch_deg, double yaw_deg, Eigen::Isometry3d& goal) {
  Eigen::Isometry3d control, parent;
  std::string error;
  if (!link.lookupPose(control_frame, control, error) || !link.lookupPose(parent_frame, parent, error)) return error;
  goal = Eigen::Isometry3d::Identity();
  goal.translation() = control.translation();
  goal.linear() = parent.linear() * poseFromXyzRpyDeg(0.0, 0.0, 0.0, roll_deg, pitch_deg, yaw_deg).linear();
  return {};
}

std::string presetForSide(const behavior_core::MirrorTable& table, const std::string& group, const std::string& side,
                          const std::vector<double>& left_degrees, std::vector<double>& degrees) {
  if (side != "right") {
    degrees = left_degrees;
    return {};
  }
  auto signs = table.joint_signs.find(group);
  degrees = signs == table.joint_signs.end() ? std::vector<double>{} : mirrorJointAngles(left_degrees, signs->second);
  if (degrees.empty())
    return "the robot's mirror table has no " + std::to_string(left_degrees.size()) + "-joint '" + group +
           "' group (joint_groups/" + group +
           " in the executor's ~mirror_table_file), which turns left-side presets "
           "into right-side ones";
  return {};
}

std::string jointCountProblem(const std::vector<double>& degrees, std::size_t joints, const std::string& part) {
  if (degrees.size() == joints) return {};
  return "jointAnglesDeg has " + std::to_string(degrees.size()) + " values; the " + part + " has " +
         std::to_string(joints) + " joints";
}

}  // namespace behavior_nodes_plugins
