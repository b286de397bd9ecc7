#include "action_executors.h"
#include "command_building.h"

#include "behavior_nodes_plugins/pose_math.h"

namespace behavior_nodes_plugins {

namespace {

constexpr std::size_t kArmJoints = 7;

std::string jointGoal(const ArmActionDefinition& arm, const RobotContext& robot, std::vector<double>& degrees) {
  if (arm.preset == kCustomPreset) {
    degrees = arm.jointAnglesDeg;
    return jointCountProblem(degrees, kArmJoints, "arm");
  }
  auto preset = leftArmPreset(arm.preset);
  if (!preset) return "unknown arm preset '" + arm.preset + "'";
  return presetForSide(robot.mirror_table, "arm", arm.side, *preset, degrees);
}

}  // namespace

std::string actionBlocker(const ArmActionDefinition& arm, const RobotContext& robot) {
  const RobotLink& link = robot.link;
  if (arm.mode == kTaskspace) return missingFrame(link, arm.parentFrame);
  std::vector<double> degrees;
  return jointGoal(arm, robot, degrees);
}

std::string sendAction(const ArmActionDefinition& arm, RobotContext& robot, const std::string& command_id, double,
                       CommandSent& sent) {
  RobotLink& link = robot.link;
  const std::uint8_t part =
      arm.side == "right" ? behavior_msgs::BodyPartCommand::RIGHT_ARM : behavior_msgs::BodyPartCommand::LEFT_ARM;
  behavior_msgs::BodyPartCommand command;
  if (arm.mode == kTaskspace) {
    Eigen::Isometry3d parent;
    std::string error;
    if (!link.lookupPose(arm.parentFrame, parent, error)) return error;
    const Eigen::Isometry3d goal =
        parent * poseFromXyzRpyDeg(arm.x, arm.y, arm.z, arm.rollDeg, arm.pitchDeg, arm.yawDeg);
    command = poseCommand(part, goal, arm.trajectoryDuration, arm.positionTolerance, arm.orientationToleranceDeg,
                          arm.holdPoseInWorld);
    sent.summary = "moving the " + arm.side + " palm to a pose in '" + arm.parentFrame + "'";
  } else {
    std::vector<double> degrees;
    std::string error = jointGoal(arm, robot, degrees);
    if (!error.empty()) return error;
    command = jointCommand(part, degrees, arm.trajectoryDuration, arm.holdPoseInWorld);
    sent.summary =
        "moving the " + arm.side + " arm to " + (arm.preset == kCustomPreset ? "its joint goal" : arm.preset);
  }
  command.command_id = command_id;
  link.send(command);
  sent.nominal_duration = arm.trajectoryDuration;
  return {};
}

}  // namespace behavior_nodes_plugins
