#pragma once
// A body-part command and the status reports about it, as the core sees them (the node converts
// behavior_msgs/BodyPartCommand and CommandStatus to and from these).

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "humanoid_wbc/body_parts.h"

namespace humanoid_wbc {

struct FramePose {
  std::string frame_id;  // any tf frame; resolved to the world when the command starts
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

enum class CommandMode { Jointspace = 0, Taskspace = 1, Trajectory = 2, Hold = 3 };

struct PartCommand {
  std::string id;
  BodyPart part = BodyPart::LeftArm;
  CommandMode mode = CommandMode::Jointspace;
  bool queue = false;  // false: override what the part holds
  std::vector<double> joint_positions;
  std::vector<FramePose> waypoints;
  std::vector<double> waypoint_times;
  double duration = 0.0;
  bool hold_pose_in_world = false;
  double position_weight = 0.0;  // 0: the part's default
  double orientation_weight = 0.0;
  double position_tolerance = 0.0;  // 0: the controller's default
  double orientation_tolerance_deg = 0.0;
};

// Values match behavior_msgs/CommandStatus.
enum class CommandState { Queued = 0, Executing = 1, Completed = 2, Failed = 3, Aborted = 4 };

struct CommandStatusUpdate {
  std::string command_id;
  CommandState state = CommandState::Queued;
  double position_error = 0.0;         // m
  double orientation_error_deg = 0.0;  // deg
  std::string reason;
  // s on the controller's clock when it expects the command to finish, counting what it adds on
  // its own (weight shifts, corrective steps); 0 when it cannot tell (and in final states).
  double expected_completion = 0.0;
};

// Empty when the command is well formed for its part, else what is wrong with it.
std::string validateCommand(const PartCommand& command);
// s a well-formed command takes once started, when the command itself says (its duration, its
// last waypoint time; HOLD 0); -1 when that depends on where the part is (duration 0).
double nominalDuration(const PartCommand& command);

}  // namespace humanoid_wbc
