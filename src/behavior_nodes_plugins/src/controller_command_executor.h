#pragma once
// What every action that commands the whole-body controller does the same way: it can execute
// only while a controller listens and its frames are in the tf tree; it sends one command with a
// fresh id when it starts; the controller's status for that id decides success or failure; it
// fails when no result comes within the timeout; halting it stops that command.

#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

#include <behavior_core/node_executor.h>

#include "behavior_nodes_plugins/robot_link.h"

namespace behavior_nodes_plugins {

// An action fails when the controller has not finished it this long after it started:
// kTimeoutFactor times its nominal duration plus kTimeoutMargin seconds.
constexpr double kTimeoutFactor = 2.0;
constexpr double kTimeoutMargin = 2.0;
inline double actionTimeout(double nominal_duration) { return kTimeoutFactor * nominal_duration + kTimeoutMargin; }

// "frame 'door_lever' is not in the tf tree", or empty when the link has the frame.
std::string missingFrame(const RobotLink& link, const std::string& frame);
// The first non-empty reason.
std::string firstReason(std::initializer_list<std::string> reasons);
// "left_palm_frame" from ("left", "palm_frame").
std::string sideFrame(const std::string& side, const std::string& frame);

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
  virtual std::string cannotExecuteReason(const RobotLink& link) const = 0;
  virtual CommandTopic topic() const { return CommandTopic::BodyPartCommand; }

  struct Sent {
    double nominal_duration = 0.0;  // s the controller should take
    std::string summary;            // logged: what was commanded
    bool nothing_to_do = false;     // succeed at once, nothing was sent
  };
  // Resolves frames, builds and sends the command with this id; returns why it could not.
  virtual std::string sendCommand(RobotLink& link, const std::string& command_id, Sent& sent) = 0;

  // Helpers for body-part commands.
  static behavior_msgs::BodyPartCommand jointCommand(std::uint8_t part, const std::vector<double>& degrees,
                                                     double duration, bool hold_pose_in_world);
  static behavior_msgs::BodyPartCommand poseCommand(std::uint8_t part, const Eigen::Isometry3d& pose_in_world,
                                                    double duration, double position_tolerance,
                                                    double orientation_tolerance_deg, bool hold_pose_in_world);
  // A goal for a part controlled by orientation (spine: chest, neck: head): the control frame's
  // current position, turned to roll, pitch, yaw relative to parent_frame.
  static std::string orientationGoal(const RobotLink& link, const std::string& control_frame,
                                     const std::string& parent_frame, double roll_deg, double pitch_deg,
                                     double yaw_deg, Eigen::Isometry3d& goal);
  // Joint degrees for a side from left-side preset angles: the right side through the mirror signs.
  static std::string presetForSide(const RobotLink& link, const std::string& group, const std::string& side,
                                   const std::vector<double>& left_degrees, std::vector<double>& degrees);
  // Why a joint list of the wrong length cannot be sent; empty when it has `joints` values.
  static std::string jointCountProblem(const std::vector<double>& degrees, std::size_t joints, const std::string& part);

 private:
  void stopCommand(behavior_core::ExecutionContext& context, const std::string& why);

  std::string command_id_;
  bool outstanding_ = false;
  double started_at_ = 0.0;
  double nominal_duration_ = 0.0;
};

// Typed access to the definition for the concrete action executors.
template <class DefinitionT>
class ControllerActionExecutor : public ControllerCommandExecutor {
 public:
  using ControllerCommandExecutor::ControllerCommandExecutor;
  const DefinitionT& definition() const { return static_cast<const DefinitionT&>(state().definition()); }
};

}  // namespace behavior_nodes_plugins
