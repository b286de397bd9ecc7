#include "action_executors.h"
#include "command_building.h"

namespace behavior_nodes_plugins {

namespace {

std::string jointGoal(const HandActionDefinition& hand, const RobotContext& robot, std::vector<double>& degrees) {
  if (hand.grip == kCustomPreset) {
    degrees = hand.jointAnglesDeg;
    return jointCountProblem(degrees, 6, "hand");
  }
  auto grip = leftHandGrip(hand.grip);
  if (!grip) return "unknown grip '" + hand.grip + "'";
  return presetForSide(robot.mirror_table, "hand", hand.side, *grip, degrees);
}

}  // namespace

std::string actionBlocker(const HandActionDefinition& hand, const RobotContext& robot) {
  std::vector<double> degrees;
  return jointGoal(hand, robot, degrees);
}

std::string sendAction(const HandActionDefinition& hand, RobotContext& robot, const std::string& command_id, double,
                       CommandSent& sent) {
  RobotLink& link = robot.link;
  std::vector<double> degrees;
  std::string error = jointGoal(hand, robot, degrees);
  if (!error.empty()) return error;
  auto command = jointCommand(
      hand.side == "right" ? behavior_msgs::BodyPartCommand::RIGHT_HAND : behavior_msgs::BodyPartCommand::LEFT_HAND,
      degrees, hand.trajectoryDuration, false);
  command.command_id = command_id;
  link.send(command);
  sent.nominal_duration = hand.trajectoryDuration;
  sent.summary = "setting the " + hand.side + " hand to " + (hand.grip == kCustomPreset ? "its joint goal" : hand.grip);
  return {};
}

}  // namespace behavior_nodes_plugins
