#include "pelvis_action_executor.h"

#include "behavior_nodes_plugins/pose_math.h"

namespace behavior_nodes_plugins {

std::string PelvisActionExecutor::cannotExecuteReason(const RobotLink& link) const {
  return missingFrame(link, definition().parentFrame);
}

std::string PelvisActionExecutor::sendCommand(RobotLink& link, const std::string& command_id, Sent& sent) {
  const PelvisActionDefinition& pelvis = definition();
  Eigen::Isometry3d parent;
  std::string error;
  if (!link.lookupPose(pelvis.parentFrame, parent, error)) return error;
  const Eigen::Isometry3d goal =
      parent * poseFromXyzRpyDeg(pelvis.x, pelvis.y, pelvis.z, pelvis.rollDeg, pelvis.pitchDeg, pelvis.yawDeg);
  auto command = poseCommand(behavior_msgs::BodyPartCommand::PELVIS, goal, pelvis.trajectoryDuration,
                             pelvis.positionTolerance, pelvis.orientationToleranceDeg, pelvis.holdPoseInWorld);
  command.command_id = command_id;
  link.send(command);
  sent.nominal_duration = pelvis.trajectoryDuration;
  sent.summary = "moving the pelvis to a pose in '" + pelvis.parentFrame + "'";
  return {};
}

}  // namespace behavior_nodes_plugins
