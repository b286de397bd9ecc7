#include "action_executors.h"
#include "command_building.h"

namespace behavior_nodes_plugins {

namespace {
constexpr const char* kChest = "chest";
// The spine is commanded by the chest's orientation; its position follows from the pelvis.
constexpr double kAnyPosition = 1.0;  // m
}  // namespace

std::string actionBlocker(const SpineActionDefinition& spine, const RobotContext& robot) {
  const RobotLink& link = robot.link;
  if (spine.mode == kTaskspace) return firstReason({missingFrame(link, spine.parentFrame), missingFrame(link, kChest)});
  return jointCountProblem(spine.jointAnglesDeg, 3, "spine");
}

std::string sendAction(const SpineActionDefinition& spine, RobotContext& robot, const std::string& command_id, double,
                       CommandSent& sent) {
  RobotLink& link = robot.link;
  behavior_msgs::BodyPartCommand command;
  if (spine.mode == kTaskspace) {
    Eigen::Isometry3d goal;
    std::string error =
        orientationGoal(link, kChest, spine.parentFrame, spine.rollDeg, spine.pitchDeg, spine.yawDeg, goal);
    if (!error.empty()) return error;
    command = poseCommand(behavior_msgs::BodyPartCommand::SPINE, goal, spine.trajectoryDuration, kAnyPosition,
                          spine.orientationToleranceDeg, spine.holdPoseInWorld);
    sent.summary = "turning the chest relative to '" + spine.parentFrame + "'";
  } else {
    command = jointCommand(behavior_msgs::BodyPartCommand::SPINE, spine.jointAnglesDeg, spine.trajectoryDuration,
                           spine.holdPoseInWorld);
    sent.summary = "moving the spine joints";
  }
  command.command_id = command_id;
  link.send(command);
  sent.nominal_duration = spine.trajectoryDuration;
  return {};
}

}  // namespace behavior_nodes_plugins
