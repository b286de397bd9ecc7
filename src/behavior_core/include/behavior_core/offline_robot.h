#pragma once
// A robot context with no robot behind it, for processes that run executors offline
// (behavior_tool dry-run, the fuzz targets, tests that need no robot): no frames, no controller,
// an empty scene, log lines dropped. The caller owns it; it outlives the executors it serves.

#include "behavior_core/behavior_scene.h"
#include "behavior_core/robot_context.h"
#include "behavior_core/robot_link.h"

namespace behavior_core {

class OfflineRobotLink : public RobotLink {
 public:
  std::string frameProblem(const std::string& frame) const override {
    return "no robot in this process to look up '" + frame + "'";
  }
  bool lookupPose(const std::string& frame, Eigen::Isometry3d&, std::string& error) const override {
    error = "no robot in this process to look up '" + frame + "'";
    return false;
  }
  bool controllerListening(CommandTopic) const override { return false; }
  void send(const behavior_msgs::FootstepPlan&) override {}
  void send(const behavior_msgs::BodyPartCommand&) override {}
  void send(const behavior_msgs::WbcStop&) override {}
  std::optional<behavior_msgs::CommandStatus> latestStatus(const std::string&) const override { return std::nullopt; }
  std::optional<behavior_msgs::WalkingLimits> walkingLimits() const override { return std::nullopt; }
};

class DiscardingLogSink : public NodeLogSink {
 public:
  void write(LogLevel, const std::string&, const std::string&) override {}
};

class OfflineRobot {
 public:
  explicit OfflineRobot(MirrorTable mirror_table = {}) : mirror_table_(std::move(mirror_table)) {}
  OfflineRobot(const OfflineRobot&) = delete;
  OfflineRobot& operator=(const OfflineRobot&) = delete;
  RobotContext& context() { return context_; }

 private:
  OfflineRobotLink link_;
  EmptyScene scene_;
  MirrorTable mirror_table_;
  DiscardingLogSink log_;
  RobotContext context_{link_, scene_, mirror_table_, log_};
};

}  // namespace behavior_core
