#pragma once
// The whole-body controller's command interface on one node handle, shared by the robot's
// controller (wbc) and its kinematic preview (wbc_preview): wbc/body_part_command, wbc/footsteps
// and wbc/stop in; wbc/command_status and the latched wbc/walking_limits out. Callbacks only
// convert and queue; the control thread takes the queue at the start of its tick and applies it.

#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include <behavior_msgs/BodyPartCommand.h>
#include <behavior_msgs/CommandStatus.h>
#include <behavior_msgs/FootstepPlan.h>
#include <behavior_msgs/WbcStop.h>
#include <ros/ros.h>

#include "humanoid_wbc/command_status_ledger.h"
#include "humanoid_wbc/whole_body_controller.h"

namespace tf2_ros {
class Buffer;
}

namespace humanoid_wbc {

// A command pose in the world through tf: the controller's and the preview's FrameResolver. The
// world frame itself needs no lookup; any other is looked up as lookup_frame (the preview's ghost
// frame for a robot frame, else the pose's own), newest transform. On failure error names the pose's
// frame and tf's reason.
bool resolveThroughTf(const tf2_ros::Buffer& buffer, const std::string& world_frame, const std::string& lookup_frame,
                      const FramePose& pose, Eigen::Isometry3d* world, std::string* error);

class ControllerTopics {
 public:
  // What the callbacks queued since the last take().
  struct Inbox {
    std::vector<PartCommand> commands;
    std::vector<behavior_msgs::FootstepPlan::ConstPtr> plans;
    std::vector<std::vector<std::string>> stops;
    std::vector<CommandStatusUpdate> refusals;
    bool empty() const { return commands.empty() && plans.empty() && stops.empty() && refusals.empty(); }
  };
  // Whether tf knows a frame now (a command naming one it does not is refused at once).
  using FrameKnown = std::function<bool(const std::string&)>;

  // log_name prefixes rosconsole lines ("wbc", "wbc_preview").
  ControllerTopics(ros::NodeHandle& nh, const ControllerParameters& parameters, FrameResolver resolver,
                   FrameKnown frame_known, std::string log_name);

  Inbox take();
  // Control thread: refusals are published, stops, commands and plans go to the controller.
  void apply(Inbox& inbox, WholeBodyController& controller);
  // Control thread, with no controller to take them: every command and plan fails with reason.
  void refuse(const Inbox& inbox, const std::string& reason);
  // Control thread: everything the controller reported since the last call, and, once per
  // republish period, the newest status of each live or just-ended command again (the ledger).
  void publishStatuses(WholeBodyController& controller);

 private:
  void onBodyPartCommand(const behavior_msgs::BodyPartCommand::ConstPtr& msg);
  void onFootsteps(const behavior_msgs::FootstepPlan::ConstPtr& msg);
  void onStop(const behavior_msgs::WbcStop::ConstPtr& msg);
  void publishStatus(const CommandStatusUpdate& update);
  static behavior_msgs::CommandStatus toMessage(const CommandStatusUpdate& update);

  FrameResolver resolver_;
  FrameKnown frame_known_;
  std::string log_name_;
  ros::Subscriber command_sub_, footstep_sub_, stop_sub_;
  ros::Publisher status_pub_, walking_limits_pub_;
  std::mutex mutex_;
  Inbox inbox_;
  CommandStatusLedger ledger_;  // control thread only
};

}  // namespace humanoid_wbc
