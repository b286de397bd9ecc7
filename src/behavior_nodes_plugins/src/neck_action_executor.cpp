#include "action_executors.h"
#include "command_building.h"

namespace behavior_nodes_plugins {

namespace {
constexpr const char* kHead = "head";
// The neck is commanded by orientation; where the head is follows from the rest of the body.
constexpr double kAnyPosition = 1.0;  // m
}  // namespace

std::string actionBlocker(const NeckActionDefinition& neck, const RobotContext& robot) {
  const RobotLink& link = robot.link;
  if (neck.mode == kTaskspace) return firstReason({missingFrame(link, neck.parentFrame), missingFrame(link, kHead)});
  return jointCountProblem(neck.jointAnglesDeg, 2, "neck");
}

std::string sendAction(const NeckActionDefinition& neck, RobotContext& robot, const std::string& command_id, double,
                       CommandSent& sent) {
  RobotLink& link = robot.link;
  behavior_msgs::BodyPartCommand command;
  if (neck.mode == kTaskspace) {
    Eigen::Isometry3d goal;
    std::string error = orientationGoal(link, kHead, neck.parentFrame, 0.0, neck.pitchDeg, neck.yawDeg, goal);
    if (!error.empty()) return error;
    command = poseCommand(behavior_msgs::BodyPartCommand::NECK, goal, neck.trajectoryDuration, kAnyPosition,
                          neck.orientationToleranceDeg, false);
    sent.summary = "turning the head relative to '" + neck.parentFrame + "'";
  } else {
    command = jointCommand(behavior_msgs::BodyPartCommand::NECK, neck.jointAnglesDeg, neck.trajectoryDuration, false);
    sent.summary = "moving the neck joints";
  }
  command.command_id = command_id;
  link.send(command);
  sent.nominal_duration = neck.trajectoryDuration;
  return {};
}

}  // namespace behavior_nodes_plugins
