#pragma once
// A robot for tests, injected as the executors' RobotContext: frames set by hand, every command
// recorded, statuses and walking limits reported by hand, a mirror table set by hand, log lines kept.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <behavior_core/behavior_scene.h>
#include <behavior_core/robot_context.h>
#include <behavior_core/robot_link.h>

namespace behavior_nodes_plugins::test_support {

using behavior_core::CommandTopic;

class FakeRobotLink : public behavior_core::RobotLink {
 public:
  std::string frameProblem(const std::string& frame) const override {
    auto problem = frame_problems.find(frame);
    if (problem != frame_problems.end()) return problem->second;
    return frames.count(frame) > 0 ? std::string() : "frame '" + frame + "' is not in the tf tree";
  }
  bool lookupPose(const std::string& frame, Eigen::Isometry3d& pose, std::string& error) const override {
    auto problem = frame_problems.find(frame);
    if (problem != frame_problems.end()) {
      error = problem->second;
      return false;
    }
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
  std::optional<behavior_msgs::WalkingLimits> walkingLimits() const override { return limits; }

  void report(const std::string& id, std::uint8_t status, const std::string& reason = "", double position_error = 0.0,
              double orientation_error_deg = 0.0, double expected_completion = 0.0) {
    behavior_msgs::CommandStatus message;
    message.command_id = id;
    message.status = status;
    message.reason = reason;
    message.position_error = position_error;
    message.orientation_error_deg = orientation_error_deg;
    if (expected_completion > 0.0) message.expected_completion.fromSec(expected_completion);
    statuses[id] = message;
  }

  std::map<std::string, Eigen::Isometry3d> frames;
  // A frame listed here is refused with this reason (stale, say), as a real link would.
  std::map<std::string, std::string> frame_problems;
  bool listening = true;
  std::vector<behavior_msgs::FootstepPlan> plans;
  std::vector<behavior_msgs::BodyPartCommand> commands;
  std::vector<behavior_msgs::WbcStop> stops;
  std::map<std::string, behavior_msgs::CommandStatus> statuses;
  std::optional<behavior_msgs::WalkingLimits> limits;
};

struct LoggedLine {
  behavior_core::LogLevel level;
  std::string node;
  std::string text;
};

class RecordingLogSink : public behavior_core::NodeLogSink {
 public:
  void write(behavior_core::LogLevel level, const std::string& node, const std::string& text) override {
    lines.push_back({level, node, text});
  }
  std::vector<LoggedLine> lines;
};

// The whole injected world; tests read and script its parts.
struct FakeRobot {
  FakeRobotLink link;
  behavior_core::EmptyScene scene;
  behavior_core::MirrorTable mirror_table;
  RecordingLogSink log;
  behavior_core::RobotContext context{link, scene, mirror_table, log};
};

}  // namespace behavior_nodes_plugins::test_support
