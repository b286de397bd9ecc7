#include "humanoid_wbc/part_command.h"

#include <cmath>

namespace humanoid_wbc {

std::string validateCommand(const PartCommand& command) {
  const BodyPartInfo& info = bodyPartInfo(command.part);
  const std::string what = "command '" + command.id + "' for " + info.name + ": ";
  if (command.id.empty()) return "command for " + info.name + " has no command_id";
  if (!std::isfinite(command.duration) || command.duration < 0) return what + "duration must be finite and >= 0";
  switch (command.mode) {
    case CommandMode::Jointspace:
      if (info.joints.empty()) return what + "the part has no joints to command in jointspace";
      if (command.joint_positions.size() != info.joints.size())
        return what + "expected " + std::to_string(info.joints.size()) + " joint_positions, got " +
               std::to_string(command.joint_positions.size());
      for (double q : command.joint_positions)
        if (!std::isfinite(q)) return what + "joint_positions must be finite";
      return "";
    case CommandMode::Taskspace:
    case CommandMode::Trajectory: {
      if (info.control_frame.empty()) return what + "the part has no control frame (use JOINTSPACE)";
      if (command.waypoints.empty()) return what + "needs at least one waypoint";
      if (command.mode == CommandMode::Taskspace && command.waypoints.size() != 1)
        return what + "TASKSPACE takes exactly one waypoint (use TRAJECTORY for more)";
      if (command.mode == CommandMode::Trajectory) {
        if (command.waypoint_times.size() != command.waypoints.size())
          return what + "waypoint_times must have one entry per waypoint";
        double previous = 0.0;
        for (double t : command.waypoint_times) {
          if (!std::isfinite(t) || t <= previous) return what + "waypoint_times must be positive and increasing";
          previous = t;
        }
      }
      for (const FramePose& waypoint : command.waypoints) {
        if (waypoint.frame_id.empty()) return what + "a waypoint has an empty frame_id";
        if (!waypoint.pose.matrix().allFinite()) return what + "a waypoint pose is not finite";
      }
      return "";
    }
    case CommandMode::Hold: return "";
  }
  return what + "unknown mode";
}

double nominalDuration(const PartCommand& command) {
  switch (command.mode) {
    case CommandMode::Hold: return 0.0;
    case CommandMode::Trajectory: return command.waypoint_times.empty() ? -1.0 : command.waypoint_times.back();
    case CommandMode::Jointspace:
    case CommandMode::Taskspace: break;
  }
  return command.duration > 0 ? command.duration : -1.0;
}

}  // namespace humanoid_wbc
