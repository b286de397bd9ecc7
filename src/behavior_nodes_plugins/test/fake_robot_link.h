#pragma once
// A RobotLink for tests: frames set by hand, every command recorded, statuses reported by hand.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "behavior_nodes_plugins/robot_link.h"

namespace behavior_nodes_plugins::test_support {

class FakeRobotLink : public RobotLink {
 public:
  bool hasFrame(const std::string& frame) const override { return frames.count(frame) > 0; }
  bool lookupPose(const std::string& frame, Eigen::Isometry3d& pose, std::string& error) const override {
    auto found = frames.find(frame);
    if (found == frames.end()) {
      error = "fake: no frame '" + frame + "'";
      return false;
    }
    pose = found->second;
    return true;
  }
  bool controllerListening(CommandTopic) const override { return listening; }
  void send(const behavior_msgs::FootstepPlan& plan) override { plans.push_back(plan); }
  void send(const behavior_msgs::BodyPartCommand& command) override { commands.push_back(command); }
  void send(const behavior_msgs::WbcStop& stop) override { stops.push_back(stop); }
  std::optional<behavior_msgs::CommandStatus> latestStatus(const std::string& id) const override {
    auto found = statuses.find(id);
    if (found == statuses.end()) return std::nullopt;
    return found->second;
  }
  WalkingLimits walkingLimits() const override { return limits; }
  std::vector<double> jointMirrorSigns(const std::string& group) const override {
    auto found = signs.find(group);
    return found == signs.end() ? std::vector<double>{} : found->second;
  }

  void report(const std::string& id, std::uint8_t status, const std::string& reason = "", double position_error = 0.0,
              double orientation_error_deg = 0.0) {
    behavior_msgs::CommandStatus message;
    message.command_id = id;
    message.status = status;
    message.reason = reason;
    message.position_error = position_error;
    message.orientation_error_deg = orientation_error_deg;
    statuses[id] = message;
  }

  std::map<std::string, Eigen::Isometry3d> frames;
  bool listening = true;
  std::vector<behavior_msgs::FootstepPlan> plans;
  std::vector<behavior_msgs::BodyPartCommand> commands;
  std::vector<behavior_msgs::WbcStop> stops;
  std::map<std::string, behavior_msgs::CommandStatus> statuses;
  WalkingLimits limits;
  std::map<std::string, std::vector<double>> signs;
};

// Installs a fresh fake for the test's lifetime.
struct FakeLinkInstalled {
  FakeLinkInstalled() : link(std::make_shared<FakeRobotLink>()) { setRobotLink(link); }
  ~FakeLinkInstalled() { setRobotLink(nullptr); }
  std::shared_ptr<FakeRobotLink> link;
};

}  // namespace behavior_nodes_plugins::test_support
