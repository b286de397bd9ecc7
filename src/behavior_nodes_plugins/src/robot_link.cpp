#include "behavior_nodes_plugins/robot_link.h"

#include <mutex>

#include "ros_robot_link.h"

namespace behavior_nodes_plugins {

namespace {

// Where no robot is reachable (no ROS in this process yet): no frames, no controller.
class DisconnectedRobotLink : public RobotLink {
 public:
  bool hasFrame(const std::string&) const override { return false; }
  bool lookupPose(const std::string& frame, Eigen::Isometry3d&, std::string& error) const override {
    error = "no robot link (ROS is not initialized in this process) to look up '" + frame + "'";
    return false;
  }
  bool controllerListening(CommandTopic) const override { return false; }
  void send(const behavior_msgs::FootstepPlan&) override {}
  void send(const behavior_msgs::BodyPartCommand&) override {}
  void send(const behavior_msgs::WbcStop&) override {}
  std::optional<behavior_msgs::CommandStatus> latestStatus(const std::string&) const override { return std::nullopt; }
  WalkingLimits walkingLimits() const override { return {}; }
  std::vector<double> jointMirrorSigns(const std::string&) const override { return {}; }
};

std::mutex link_mutex;
std::shared_ptr<RobotLink> installed_link;

}  // namespace

const char* topicName(CommandTopic topic) {
  switch (topic) {
    case CommandTopic::Footsteps: return "/wbc/footsteps";
    case CommandTopic::BodyPartCommand: return "/wbc/body_part_command";
  }
  return "?";
}

RobotLink& robotLink() {
  std::lock_guard<std::mutex> lock(link_mutex);
  if (!installed_link) installed_link = makeRosRobotLinkIfRosIsUp();
  if (installed_link) return *installed_link;
  static DisconnectedRobotLink disconnected;
  return disconnected;
}

void setRobotLink(std::shared_ptr<RobotLink> link) {
  std::lock_guard<std::mutex> lock(link_mutex);
  installed_link = std::move(link);
}

}  // namespace behavior_nodes_plugins
