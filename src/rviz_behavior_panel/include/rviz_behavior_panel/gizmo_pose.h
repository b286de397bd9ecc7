#pragma once
// Between a pose goal's fields (x, y, z in meters, rollDeg, pitchDeg, yawDeg relative to
// parentFrame) and the pose of the 6-DoF gizmo that edits them. No ROS node, no Qt.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <geometry_msgs/Pose.h>

#include "rviz_behavior_panel/authoring_geometry.h"

namespace rviz_behavior_panel {

geometry_msgs::Pose toPoseMessage(const PoseGoal& goal);

// The fields a dragged pose changes, each with its new value rounded as files round it (1 mm,
// 0.01 deg); fields that would not change are left out. Angles come from the dragged rotation as
// fixed-axis roll, pitch, yaw (tf2's convention).
std::vector<std::pair<std::string, double>> changedPoseFields(const PoseGoal& goal, const geometry_msgs::Pose& dragged);

// The goal with those field values applied.
PoseGoal withFields(PoseGoal goal, const std::vector<std::pair<std::string, double>>& fields);

// A footstep's gizmo pose: on the sole, turned by its yaw.
geometry_msgs::Pose toPoseMessage(const FootstepGoal& step);
// The footsteps with step `index` moved to the dragged pose (x, y and the yaw about z; z and side
// kept), rounded like files, as the JSON array the `footsteps` field takes; nullopt when that
// changes nothing.
std::optional<std::string> movedFootstepsJson(const std::vector<FootstepGoal>& steps, std::size_t index,
                                              const geometry_msgs::Pose& dragged);

}  // namespace rviz_behavior_panel
