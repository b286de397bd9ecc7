#pragma once
// What every action that commands the whole-body controller does the same way: it can execute
// only while a controller listens and its frames are in the tf tree and fresh; it sends one command
// with a fresh id when it starts; the controller's status for that id decides success or failure;
// it fails when no result comes by its deadline, when the controller goes away, or when one of its
// frames goes missing or stale while it runs (a stop is sent); halting it stops that command. The robot it talks to
// is the RobotContext it was created with.

#include <string>

#include <behavior_core/node_executor.h>
#include <behavior_core/robot_link.h>

namespace behavior_nodes_plugins {

// An action fails when the controller has not finished it kTimeoutFactor times its expected time
// plus kTimeoutMargin seconds after it started. The expected time is the action's nominal duration,
// or longer when the controller's status expects to finish later (CommandStatus.expected_completion:
// weight shifts and corrective steps are the controller's to count).
constexpr double kTimeoutFactor = 2.0;
constexpr double kTimeoutMargin = 2.0;
inline double actionTimeout(double expected_duration) { return kTimeoutFactor * expected_duration + kTimeoutMargin; }
// s after which a command the controller has said nothing of is sent again, under the same id (the
// controller runs an id once; it says each command's status at least every 0.1 s while it lives).
constexpr double kResendAfter = 1.0;

// What an action's sendCommand reports.
struct CommandSent {
  double nominal_duration = 0.0;  // s the controller should take
  std::string summary;            // logged: what was commanded
  bool nothing_to_do = false;     // succeed at once, nothing was sent
};

class ControllerCommandExecutor : public behavior_core::NodeExecutor {
 public:
  using NodeExecutor::NodeExecutor;

  void update(behavior_core::ExecutionContext& context) final;
  behavior_core::LeafResult start(behavior_core::ExecutionContext& context) final;
  behavior_core::LeafResult poll(behavior_core::ExecutionContext& context) final;
  void halt(behavior_core::ExecutionContext& context) final;

  // The id of the command this action sent last (tests, logs).
  const std::string& commandId() const { return command_id_; }

 protected:
  // What a command sent now would need and lacks; empty when it could be sent.
  virtual std::string cannotExecuteReason() const = 0;
  virtual behavior_core::CommandTopic topic() const = 0;
  // Resolves frames, builds and sends the command with this id at now (s, the executor clock);
  // returns why it could not.
  virtual std::string sendCommand(const std::string& command_id, double now, CommandSent& sent) = 0;

 private:
  void stopCommand(behavior_core::ExecutionContext& context, const std::string& why);

  std::string command_id_;
  bool outstanding_ = false;
  double started_at_ = 0.0;
  double resend_at_ = 0.0;  // the executor clock's s; while no status has come
  double nominal_duration_ = 0.0;
};

}  // namespace behavior_nodes_plugins
