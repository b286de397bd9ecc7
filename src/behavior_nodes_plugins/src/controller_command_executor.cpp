#include "controller_command_executor.h"

#include <atomic>
#include <cstdio>
#include <random>

#include <tf2_eigen/tf2_eigen.h>

#include "behavior_nodes_plugins/joint_presets.h"
#include "behavior_nodes_plugins/pose_math.h"

namespace behavior_nodes_plugins {

using behavior_core::ExecutionContext;
using behavior_core::LeafResult;
using behavior_core::LogLevel;
using behavior_msgs::CommandStatus;

namespace {

std::string format(const char* pattern, double a, double b = 0.0) {
  char text[160];
  std::snprintf(text, sizeof(text), pattern, a, b);
  return text;
}

// Unique across executor restarts, so a controller's status for an old command never answers a new one.
std::string freshCommandId(const std::string& node_name) {
  static const unsigned session = std::random_device{}() & 0xffffffu;
  static std::atomic<unsigned long> counter{0};
  char suffix[48];
  std::snprintf(suffix, sizeof(suffix), "#%06x-%lu", session, ++counter);
  return node_name + suffix;
}

const char* statusName(std::uint8_t status) {
  switch (status) {
    case CommandStatus::QUEUED: return "queued";
    case CommandStatus::EXECUTING: return "executing";
    case CommandStatus::COMPLETED: return "completed";
    case CommandStatus::FAILED: return "failed";
    case CommandStatus::ABORTED: return "aborted";
  }
  return "unknown";
}

std::string errors(const CommandStatus& status) {
  return format("position error %.3f m, orientation error %.1f deg", status.position_error,
                status.orientation_error_deg);
}

}  // namespace

std::string missingFrame(const RobotLink& link, const std::string& frame) {
  if (frame.empty()) return "no frame named";
  return link.hasFrame(frame) ? std::string() : "frame '" + frame + "' is not in the tf tree";
}

std::string firstReason(std::initializer_list<std::string> reasons) {
  for (const auto& reason : reasons)
    if (!reason.empty()) return reason;
  return {};
}

std::string sideFrame(const std::string& side, const std::string& frame) { return side + "_" + frame; }

void ControllerCommandExecutor::update(ExecutionContext&) {
  const RobotLink& link = robotLink();
  if (!link.controllerListening(topic())) {
    state().setCanExecute(false, std::string("no whole-body controller is listening on ") + topicName(topic()));
    return;
  }
  std::string reason = cannotExecuteReason(link);
  const bool can_execute = reason.empty();  // before the reason is moved from
  state().setCanExecute(can_execute, std::move(reason));
}

LeafResult ControllerCommandExecutor::start(ExecutionContext& context) {
  RobotLink& link = robotLink();
  command_id_ = freshCommandId(state().definition().name);
  outstanding_ = false;
  started_at_ = context.now();
  Sent sent;
  std::string error = cannotExecuteReason(link);
  if (error.empty()) error = sendCommand(link, command_id_, sent);
  if (!error.empty()) {
    log(context, LogLevel::Error, "cannot start: " + error);
    return LeafResult::Failed;
  }
  if (sent.nothing_to_do) {
    log(context, LogLevel::Info, sent.summary);
    return LeafResult::Succeeded;
  }
  outstanding_ = true;
  nominal_duration_ = sent.nominal_duration;
  log(context, LogLevel::Info, sent.summary + " as " + command_id_ + format(" (nominal %.2f s)", nominal_duration_));
  return LeafResult::Running;
}

LeafResult ControllerCommandExecutor::poll(ExecutionContext& context) {
  if (!outstanding_) return LeafResult::Failed;
  const double elapsed = context.now() - started_at_;
  const auto status = robotLink().latestStatus(command_id_);
  if (status) {
    switch (status->status) {
      case CommandStatus::COMPLETED:
        outstanding_ = false;
        log(context, LogLevel::Info, format("completed in %.2f s", elapsed) + " (" + errors(*status) + ")");
        return LeafResult::Succeeded;
      case CommandStatus::FAILED:
        outstanding_ = false;
        log(context, LogLevel::Error,
            "controller failed: " + (status->reason.empty() ? std::string("no reason given") : status->reason) + " (" +
                errors(*status) + ")");
        return LeafResult::Failed;
      case CommandStatus::ABORTED:
        outstanding_ = false;
        log(context, LogLevel::Error,
            "aborted by the controller: " + (status->reason.empty() ? std::string("no reason given") : status->reason));
        return LeafResult::Failed;
      default:
        break;
    }
  }
  const double timeout = actionTimeout(nominal_duration_);
  if (elapsed > timeout) {
    stopCommand(context, "timeout");
    log(context, LogLevel::Error,
        format("timed out after %.2f s (nominal %.2f s", elapsed, nominal_duration_) +
            format(", limit %.2f s); last controller status: ", timeout) +
            (status ? statusName(status->status) : "none"));
    return LeafResult::Failed;
  }
  return LeafResult::Running;
}

void ControllerCommandExecutor::halt(ExecutionContext& context) { stopCommand(context, "halted"); }

void ControllerCommandExecutor::stopCommand(ExecutionContext& context, const std::string& why) {
  if (!outstanding_) return;
  outstanding_ = false;
  behavior_msgs::WbcStop stop;
  stop.command_ids.push_back(command_id_);
  robotLink().send(stop);
  log(context, LogLevel::Warn, why + ": sent a stop for " + command_id_);
}

behavior_msgs::BodyPartCommand ControllerCommandExecutor::jointCommand(std::uint8_t part,
                                                                       const std::vector<double>& degrees,
                                                                       double duration, bool hold_pose_in_world) {
  behavior_msgs::BodyPartCommand command;
  command.part = part;
  command.mode = behavior_msgs::BodyPartCommand::JOINTSPACE;
  command.queue_mode = behavior_msgs::BodyPartCommand::OVERRIDE;
  command.joint_positions = degreesToRadians(degrees);
  command.duration = duration;
  command.hold_pose_in_world = hold_pose_in_world;
  return command;
}

behavior_msgs::BodyPartCommand ControllerCommandExecutor::poseCommand(std::uint8_t part,
                                                                      const Eigen::Isometry3d& pose_in_world,
                                                                      double duration, double position_tolerance,
                                                                      double orientation_tolerance_deg,
                                                                      bool hold_pose_in_world) {
  behavior_msgs::BodyPartCommand command;
  command.part = part;
  command.mode = behavior_msgs::BodyPartCommand::TASKSPACE;
  command.queue_mode = behavior_msgs::BodyPartCommand::OVERRIDE;
  geometry_msgs::PoseStamped goal;
  goal.header.frame_id = kWorldFrame;
  goal.pose = tf2::toMsg(pose_in_world);
  command.waypoints.push_back(goal);
  command.duration = duration;
  command.position_tolerance = position_tolerance;
  command.orientation_tolerance_deg = orientation_tolerance_deg;
  command.hold_pose_in_world = hold_pose_in_world;
  return command;
}

std::string ControllerCommandExecutor::orientationGoal(const RobotLink& link, const std::string& control_frame,
                                                       const std::string& parent_frame, double roll_deg,
                                                       double pitch_deg, double yaw_deg, Eigen::Isometry3d& goal) {
  Eigen::Isometry3d control, parent;
  std::string error;
  if (!link.lookupPose(control_frame, control, error) || !link.lookupPose(parent_frame, parent, error)) return error;
  goal = Eigen::Isometry3d::Identity();
  goal.translation() = control.translation();
  goal.linear() = parent.linear() * poseFromXyzRpyDeg(0.0, 0.0, 0.0, roll_deg, pitch_deg, yaw_deg).linear();
  return {};
}

std::string ControllerCommandExecutor::presetForSide(const RobotLink& link, const std::string& group,
                                                     const std::string& side, const std::vector<double>& left_degrees,
                                                     std::vector<double>& degrees) {
  if (side != "right") {
    degrees = left_degrees;
    return {};
  }
  degrees = mirrorJointAngles(left_degrees, link.jointMirrorSigns(group));
  if (degrees.empty())
    return "the robot's mirror table has no " + std::to_string(left_degrees.size()) + "-joint '" + group +
           "' group (~mirror_table/joint_groups/" + group + "), which turns left-side presets into right-side ones";
  return {};
}

std::string ControllerCommandExecutor::jointCountProblem(const std::vector<double>& degrees, std::size_t joints,
                                                         const std::string& part) {
  if (degrees.size() == joints) return {};
  return "jointAnglesDeg has " + std::to_string(degrees.size()) + " values; the " + part + " has " +
         std::to_string(joints) + " joints";
}

}  // namespace behavior_nodes_plugins
