#include "arm_action_executor.h"

#include "behavior_nodes_plugins/pose_math.h"

namespace behavior_nodes_plugins {

namespace {
constexpr std::size_t kArmJoints = 7;
}

std::string ArmActionExecutor::jointGoal(const RobotLink& link, std::vector<double>& degrees) const {
  const ArmActionDefinition& arm = definition();
  if (arm.preset == kCustomPreset) {
    degrees = arm.jointAnglesDeg;
    return jointCountProblem(degrees, kArmJoints, "arm");
  }
  auto preset = leftArmPreset(arm.preset);
  if (!preset) return "unknown arm preset '" + arm.preset + "'";
  return presetForSide(link, "arm", arm.side, *preset, degrees);
}

std::string ArmActionExecutor::cannotExecuteReason(const RobotLink& link) const {
  const ArmActionDefinition& arm = definition();
  if (arm.mode == kTaskspace) return missingFrame(link, arm.parentFrame);
  std::vector<double> degrees;
  return jointGoal(link, degrees);
}

std::string ArmActionExecutor::sendCommand(RobotLink& link, const std::string& command_id, Sent& sent) {
  const ArmActionDefinition& arm = definition();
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
    std::string error = jointGoal(link, degrees);
    if (!error.empty()) return error;
    command = jointCommand(part, degrees, arm.trajectoryDuration, arm.holdPoseInWorld);
    sent.summary = "moving the " + arm.side + " arm to " + (arm.preset == kCustomPreset ? "its joint goal" : arm.preset);
  }
  command.command_id = command_id;
  link.send(command);
  sent.nominal_duration = arm.trajectoryDuration;
  return {};
}

}  // namespace behavior_nodes_plugins
