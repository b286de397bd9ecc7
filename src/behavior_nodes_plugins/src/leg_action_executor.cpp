#include "action_executors.h"
#include "command_building.h"

#include "behavior_nodes_plugins/pose_math.h"

namespace behavior_nodes_plugins {

std::string actionBlocker(const LegActionDefinition& leg, const RobotContext& robot) {
  const RobotLink& link = robot.link;
  if (leg.mode == kTaskspace) return missingFrame(link, leg.parentFrame);
  return jointCountProblem(leg.jointAnglesDeg, 6, "leg");
}

std::string sendAction(const LegActionDefinition& leg, RobotContext& robot, const std::string& command_id, double,
                       CommandSent& sent) {
  RobotLink& link = robot.link;
  const std::uint8_t part =
      leg.side == "right" ? behavior_msgs::BodyPartCommand::RIGHT_LEG : behavior_msgs::BodyPartCommand::LEFT_LEG;
  behavior_msgs::BodyPartCommand command;
  if (leg.mode == kTaskspace) {
    Eigen::Isometry3d parent;
    std::string error;
    if (!link.lookupPose(leg.parentFrame, parent, error)) return error;
    const Eigen::Isometry3d goal =
        parent * poseFromXyzRpyDeg(leg.x, leg.y, leg.z, leg.rollDeg, leg.pitchDeg, leg.yawDeg);
    command = poseCommand(part, goal, leg.trajectoryDuration, leg.positionTolerance, leg.orientationToleranceDeg,
                          leg.holdPoseInWorld);
    sent.summary = "moving the " + leg.side + " sole to a pose in '" + leg.parentFrame + "'";
  } else {
    command = jointCommand(part, leg.jointAnglesDeg, leg.trajectoryDuration, leg.holdPoseInWorld);
    sent.summary = "moving the " + leg.side + " leg joints";
  }
  command.command_id = command_id;
  link.send(command);
  // The controller first moves the weight over the other foot (its status says when it expects to end).
  const auto limits = link.walkingLimits();
  sent.nominal_duration = leg.trajectoryDuration + (limits ? limits->leg_weight_shift_time : 0.0);
  return {};
}

}  // namespace behavior_nodes_plugins
