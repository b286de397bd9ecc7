#include "action_executors.h"
#include "command_building.h"

#include "behavior_nodes_plugins/pose_math.h"

namespace behavior_nodes_plugins {

std::string actionBlocker(const PelvisActionDefinition& pelvis, const RobotContext& robot) {
  return missingFrame(robot.link, pelvis.parentFrame);
}

std::string sendAction(const PelvisActionDefinition& pelvis, RobotContext& robot, const std::string& command_id, double,
                       CommandSent& sent) {
  RobotLink& link = robot.link;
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
