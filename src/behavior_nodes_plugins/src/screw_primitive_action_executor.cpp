#include "action_executors.h"
#include "command_building.h"

#include <cstdio>

#include <tf2_eigen/tf2_eigen.h>

#include "behavior_nodes_plugins/pose_math.h"
#include "behavior_nodes_plugins/screw_helix.h"

namespace behavior_nodes_plugins {

std::string actionBlocker(const ScrewPrimitiveActionDefinition& screw, const RobotContext& robot) {
  const RobotLink& link = robot.link;
  if (screw.screwAxisPose.size() != 6)
    return "screwAxisPose has " + std::to_string(screw.screwAxisPose.size()) +
           " numbers; it needs 6: [x, y, z, rollDeg, pitchDeg, yawDeg]";
  return firstReason({missingFrame(link, screw.objectFrame), missingFrame(link, sideFrame(screw.side, "palm_frame"))});
}

std::string sendAction(const ScrewPrimitiveActionDefinition& screw, RobotContext& robot, const std::string& command_id,
                       double, CommandSent& sent) {
  RobotLink& link = robot.link;
  Eigen::Isometry3d palm, object;
  std::string error;
  if (!link.lookupPose(sideFrame(screw.side, "palm_frame"), palm, error) ||
      !link.lookupPose(screw.objectFrame, object, error))
    return error;
  const ScrewMotion motion = screwAboutPoseX(object * poseFromList(screw.screwAxisPose), screw.translation,
                                             degreesToRadians(screw.rotationDeg), screw.maxLinearSpeed,
                                             degreesToRadians(screw.maxAngularSpeedDeg));
  TimedWaypoints trajectory;
  error = planScrewHelix(palm, motion, trajectory);
  if (!error.empty()) return error;

  behavior_msgs::BodyPartCommand command;
  command.command_id = command_id;
  command.part =
      screw.side == "right" ? behavior_msgs::BodyPartCommand::RIGHT_ARM : behavior_msgs::BodyPartCommand::LEFT_ARM;
  command.mode = behavior_msgs::BodyPartCommand::TRAJECTORY;
  command.queue_mode = behavior_msgs::BodyPartCommand::OVERRIDE;
  for (std::size_t i = 0; i < trajectory.poses.size(); ++i) {
    geometry_msgs::PoseStamped waypoint;
    waypoint.header.frame_id = behavior_core::kWorldFrame;
    waypoint.pose = tf2::toMsg(trajectory.poses[i]);
    command.waypoints.push_back(waypoint);
    command.waypoint_times.push_back(trajectory.times[i]);
  }
  command.duration = trajectory.duration();
  command.position_tolerance = screw.positionTolerance;
  command.orientation_tolerance_deg = screw.orientationToleranceDeg;
  command.hold_pose_in_world = screw.holdPoseInWorld;
  link.send(command);

  char summary[200];
  std::snprintf(summary, sizeof(summary),
                "screwing the %s palm %.1f deg and %.3f m about an axis of '%s' (%zu waypoints)", screw.side.c_str(),
                screw.rotationDeg, screw.translation, screw.objectFrame.c_str(), trajectory.poses.size());
  sent.summary = summary;
  sent.nominal_duration = trajectory.duration();
  return {};
}

}  // namespace behavior_nodes_plugins
