#include "leg_action_executor.h"

#include "behavior_nodes_plugins/pose_math.h"

namespace behavior_nodes_plugins {

std::string LegActionExecutor::cannotExecuteReason(const RobotLink& link) const {
  const LegActionDefinition& leg = definition();
  if (leg.mode == kTaskspace) return missingFrame(link, leg.parentFrame);
  return jointCountProblem(leg.jointAnglesDeg, 6, "leg");
}

std::string LegActionExecutor::sendCommand(RobotLink& link, const std::string& command_id, Sent& sent) {
  const LegActionDefinition& leg = definition();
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
  // The controller first moves the weight over the other foot.
  sent.nominal_duration = leg.trajectoryDuration + link.walkingLimits().leg_weight_shift_time;
  return {};
}

}  // namespace behavior_nodes_plugins
