#include "controller_topics.h"

#include <set>

#include <behavior_msgs/CommandStatus.h>
#include <behavior_msgs/WalkingLimits.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/buffer.h>

#include "message_conversion.h"

namespace humanoid_wbc {

bool resolveThroughTf(const tf2_ros::Buffer& buffer, const std::string& world_frame, const std::string& lookup_frame,
                      const FramePose& pose, Eigen::Isometry3d* world, std::string* error) {
  if (pose.frame_id == world_frame) {
    *world = pose.pose;
    return true;
  }
  try {
    *world = tf2::transformToEigen(buffer.lookupTransform(world_frame, lookup_frame, ros::Time(0))) * pose.pose;
    return true;
  } catch (const tf2::TransformException& e) {
    *error = "unknown frame '" + pose.frame_id + "': " + e.what();
    return false;
  }
}

ControllerTopics::ControllerTopics(ros::NodeHandle& nh, const ControllerParameters& parameters, FrameResolver resolver,
                                   FrameKnown frame_known, std::string log_name)
    : resolver_(std::move(resolver)),
      frame_known_(std::move(frame_known)),
      log_name_(std::move(log_name)),
      ledger_(parameters.status_period) {
  status_pub_ = nh.advertise<behavior_msgs::CommandStatus>("wbc/command_status", 100);
  // Latched: footstep planners plan nothing until they have the controller's limits.
  walking_limits_pub_ = nh.advertise<behavior_msgs::WalkingLimits>("wbc/walking_limits", 1, true);
  walking_limits_pub_.publish(walkingLimits(parameters));
  command_sub_ = nh.subscribe("wbc/body_part_command", 50, &ControllerTopics::onBodyPartCommand, this);
  footstep_sub_ = nh.subscribe("wbc/footsteps", 20, &ControllerTopics::onFootsteps, this);
  stop_sub_ = nh.subscribe("wbc/stop", 20, &ControllerTopics::onStop, this);
}

void ControllerTopics::onBodyPartCommand(const behavior_msgs::BodyPartCommand::ConstPtr& msg) {
  PartCommand command;
  std::string error = fromMessage(*msg, &command);
  // Frames unknown to tf fail at once, naming the frame.
  for (size_t i = 0; error.empty() && i < command.waypoints.size(); ++i) {
    const std::string& frame = command.waypoints[i].frame_id;
    if (!frame.empty() && !frame_known_(frame))
      error = "command '" + command.id + "': unknown frame '" + frame + "' (not in tf)";
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (error.empty()) {
    inbox_.commands.push_back(command);
    return;
  }
  CommandStatusUpdate refusal;
  refusal.command_id = msg->command_id;
  refusal.state = CommandState::Failed;
  refusal.reason = error;
  inbox_.refusals.push_back(refusal);
  ROS_WARN("%s: %s", log_name_.c_str(), error.c_str());
}

void ControllerTopics::onFootsteps(const behavior_msgs::FootstepPlan::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  inbox_.plans.push_back(msg);
}

void ControllerTopics::onStop(const behavior_msgs::WbcStop::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  inbox_.stops.push_back(msg->command_ids);
}

ControllerTopics::Inbox ControllerTopics::take() {
  Inbox taken;
  std::lock_guard<std::mutex> lock(mutex_);
  std::swap(taken, inbox_);
  return taken;
}

void ControllerTopics::apply(Inbox& inbox, WholeBodyController& controller) {
  for (const CommandStatusUpdate& refusal : inbox.refusals) publishStatus(refusal);
  for (const auto& ids : inbox.stops) controller.stop(ids);
  // An id the controller has taken is a command the executor sent again, having heard nothing of
  // it (its statuses were lost): it runs once, and its newest status is said again at once.
  std::set<std::string> taken;
  const auto new_id = [&](const std::string& id) {
    if (const CommandStatusUpdate* said = ledger_.latest(id)) {
      status_pub_.publish(toMessage(*said));
      return false;
    }
    return taken.insert(id).second;
  };
  for (const PartCommand& command : inbox.commands)
    if (new_id(command.id)) controller.submit(command);
  for (const auto& plan : inbox.plans) {
    if (!new_id(plan->command_id)) continue;
    std::vector<PlannedFootstep> steps;
    const std::string error = fromMessage(*plan, resolver_, &steps);
    if (!error.empty()) {
      CommandStatusUpdate refusal;
      refusal.command_id = plan->command_id;
      refusal.state = CommandState::Failed;
      refusal.reason = error;
      publishStatus(refusal);
      continue;
    }
    controller.submitFootsteps(plan->command_id, steps, plan->queue_mode == behavior_msgs::FootstepPlan::OVERRIDE);
  }
}

void ControllerTopics::refuse(const Inbox& inbox, const std::string& reason) {
  CommandStatusUpdate refusal;
  refusal.state = CommandState::Failed;
  refusal.reason = reason;
  for (const PartCommand& command : inbox.commands) {
    refusal.command_id = command.id;
    publishStatus(refusal);
  }
  for (const auto& plan : inbox.plans) {
    refusal.command_id = plan->command_id;
    publishStatus(refusal);
  }
}

void ControllerTopics::publishStatuses(WholeBodyController& controller) {
  for (const CommandStatusUpdate& update : controller.takeStatusUpdates()) publishStatus(update);
  for (const CommandStatusUpdate& update : ledger_.due(ros::Time::now().toSec()))
    status_pub_.publish(toMessage(update));
}

void ControllerTopics::publishStatus(const CommandStatusUpdate& update) {
  ledger_.record(update, ros::Time::now().toSec());
  if (update.state == CommandState::Failed || update.state == CommandState::Aborted)
    ROS_INFO("%s: %s %s: %s", log_name_.c_str(), update.command_id.c_str(),
             update.state == CommandState::Failed ? "failed" : "aborted", update.reason.c_str());
  status_pub_.publish(toMessage(update));
}

behavior_msgs::CommandStatus ControllerTopics::toMessage(const CommandStatusUpdate& update) {
  behavior_msgs::CommandStatus msg;
  msg.header.stamp = ros::Time::now();
  msg.command_id = update.command_id;
  msg.status = static_cast<uint8_t>(update.state);
  msg.position_error = update.position_error;
  msg.orientation_error_deg = update.orientation_error_deg;
  msg.reason = update.reason;
  if (update.expected_completion > 0) msg.expected_completion = ros::Time(update.expected_completion);
  return msg;
}

}  // namespace humanoid_wbc
