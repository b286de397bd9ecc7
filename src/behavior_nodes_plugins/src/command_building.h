#pragma once
// What the action types share when they build a controller command: reasons a command cannot be
// sent, joint and pose commands, orientation goals, and right-side presets through the robot's
// mirror table.

#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include <behavior_core/mirror.h>
#include <behavior_core/robot_link.h>
#include <behavior_msgs/BodyPartCommand.h>

namespace behavior_nodes_plugins {

using behavior_core::RobotLink;

// "frame 'door_lever' is not in the tf tree" (or stale: RobotLink::frameProblem), or empty when the link
// can use the frame.
std::string missingFrame(const RobotLink& link, const std::string& frame);
// The first non-empty reason.
std::string firstReason(std::initializer_list<std::string> reasons);
// "left_palm_frame" from ("left", "palm_frame").
std::string sideFrame(const std::string& side, const std::string& frame);

behavior_msgs::BodyPartCommand jointCommand(std::uint8_t part, const std::vector<double>& degrees, double duration,
                                            bool hold_pose_in_world);
behavior_msgs::BodyPartCommand poseCommand(std::uint8_t part, const Eigen::Isometry3d& pose_in_world, double duration,
                                           double position_tolerance, double orientation_tolerance_deg,
                                           bool hold_pose_in_world);
// A goal for a part controlled by orientation (spine: chest, neck: head): the control frame's
// current position, turned to roll, pitch, yaw relative to parent_frame.
std::string orientationGoal(const RobotLink& link, const std::string& control_frame, const std::string& parent_frame,
                            double roll_deg, double pitch_deg, double yaw_deg, Eigen::Isometry3d& goal);
// Joint degrees for a side from left-side preset angles: the right side through the mirror table.
std::string presetForSide(const behavior_core::MirrorTable& table, const std::string& group, const std::string& side,
                          const std::vector<double>& left_degrees, std::vector<double>& degrees);
// Why a joint list of the wrong length cannot be sent; empty when it has `joints` values.
std::string jointCountProblem(const std::vector<double>& degrees, std::size_t joints, const std::string& part);

}  // namespace behavior_nodes_plugins
