#include "controller_command_executor.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <random>

namespace behavior_nodes_plugins {

using behavior_core::ExecutionContext;
using behavior_core::LeafResult;
using behavior_core::LogLevel;
using behavior_core::topicName;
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

void ControllerCommandExecutor::update(ExecutionContext&) {
  if (!robot().link.controllerListening(topic())) {
    state().setCanExecute(
        false, std::string("no whole-body controller is listening on ") + robot().link.commandTopicName(topic()));
    return;
  }
  std::string reason = cannotExecuteReason();
  const bool can_execute = reason.empty();  // before the reason is moved from
  state().setCanExecute(can_execute, std::move(reason));
}

LeafResult ControllerCommandExecutor::start(ExecutionContext& context) {
  command_id_ = freshCommandId(state().definition().name);
  outstanding_ = false;
  started_at_ = context.now();
  CommandSent sent;
  std::string error = cannotExecuteReason();
  if (error.empty()) error = sendCommand(command_id_, context.now(), sent);
  if (!error.empty()) {
    log(context, LogLevel::Error, "cannot start: " + error);
    return LeafResult::Failed;
  }
  if (sent.nothing_to_do) {
    log(context, LogLevel::Info, sent.summary);
    return LeafResult::Succeeded;
  }
  outstanding_ = true;
  resend_at_ = started_at_ + kResendAfter;
  nominal_duration_ = sent.nominal_duration;
  log(context, LogLevel::Info, sent.summary + " as " + command_id_ + format(" (nominal %.2f s)", nominal_duration_));
  return LeafResult::Running;
}

LeafResult ControllerCommandExecutor::poll(ExecutionContext& context) {
  if (!outstanding_) return LeafResult::Failed;
  const double elapsed = context.now() - started_at_;
  const auto status = robot().link.latestStatus(command_id_);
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
      default: break;
    }
  }
  // A controller that died (or was cut off) answers nothing: fail at once, not at the timeout. A
  // restarted controller subscribes again and the next action is sent to it.
  if (!robot().link.controllerListening(topic())) {
    outstanding_ = false;
    log(context, LogLevel::Error,
        std::string("controller lost: no whole-body controller listens on ") + robot().link.commandTopicName(topic()) +
            format(" any more (%.2f s into the action)", elapsed));
    return LeafResult::Failed;
  }
  // Silence: the command, or every status of it, was lost on a connection still coming up. The
  // controller runs an id once, so sending it again is safe either way.
  if (!status && context.now() >= resend_at_) {
    CommandSent again;
    const std::string error = sendCommand(command_id_, context.now(), again);
    resend_at_ = context.now() + kResendAfter;
    log(context, LogLevel::Warn,
        format("no status from the controller %.2f s into the action: ", elapsed) +
            (error.empty() ? "sent " + command_id_ + " again" : "cannot send it again: " + error));
  }
  // The goal went to the controller in world coordinates, resolved from frames when the action
  // started. A frame that goes missing or stale since (its publisher died, the scene object was
  // deleted) means the robot would keep acting on something nobody sees any more: stop it.
  const std::string lost = cannotExecuteReason();
  if (!lost.empty()) {
    stopCommand(context, "lost mid-action");
    log(context, LogLevel::Error, "lost mid-action: " + lost + format(" (%.2f s into the action)", elapsed));
    return LeafResult::Failed;
  }
  // The controller knows what it adds to a command (weight shifts, corrective steps); its expected
  // completion lengthens the action's own estimate, never shortens it.
  double expected = nominal_duration_;
  if (status && !status->expected_completion.isZero())
    expected = std::max(expected, status->expected_completion.toSec() - started_at_);
  const double timeout = actionTimeout(expected);
  if (elapsed > timeout) {
    stopCommand(context, "timeout");
    log(context, LogLevel::Error,
        format("timed out after %.2f s (expected %.2f s", elapsed, expected) +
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
  robot().link.send(stop);
  log(context, LogLevel::Warn, why + ": sent a stop for " + command_id_);
}

}  // namespace behavior_nodes_plugins
