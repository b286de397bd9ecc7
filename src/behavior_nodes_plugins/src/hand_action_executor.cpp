#include "hand_action_executor.h"

namespace behavior_nodes_plugins {

std::string HandActionExecutor::jointGoal(const RobotLink& link, std::vector<double>& degrees) const {
  const HandActionDefinition& hand = definition();
  if (hand.grip == kCustomPreset) {
    degrees = hand.jointAnglesDeg;
    return jointCountProblem(degrees, 6, "hand");
  }
  auto grip = leftHandGrip(hand.grip);
  if (!grip) return "unknown grip '" + hand.grip + "'";
  return presetForSide(link, "hand", hand.side, *grip, degrees);
}

std::string HandActionExecutor::cannotExecuteReason(const RobotLink& link) const {
  std::vector<double> degrees;
  return jointGoal(link, degrees);
}

std::string HandActionExecutor::sendCommand(RobotLink& link, const std::string& command_id, Sent& sent) {
  const HandActionDefinition& hand = definition();
  std::vector<double> degrees;
  std::string error = jointGoal(link, degrees);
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
