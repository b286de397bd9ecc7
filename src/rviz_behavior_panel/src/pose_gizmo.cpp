#include "rviz_behavior_panel/pose_gizmo.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <interactive_markers/interactive_marker_server.h>
#include <ros/console.h>

#include "rviz_behavior_panel/gizmo_pose.h"

namespace rviz_behavior_panel {

using visualization_msgs::InteractiveMarker;
using visualization_msgs::InteractiveMarkerControl;
using visualization_msgs::InteractiveMarkerFeedback;

namespace {
// Writes while dragging at most this often; mouse-up always writes the final pose.
constexpr double kWritePeriod = 0.2;

// Control i moves along (or turns about) axis i: x, y, z; field i (x, y, z) or 3 + i (rollDeg, pitchDeg, yawDeg).
void addAxisControls(InteractiveMarker& marker, const std::array<bool, 6>& editable) {
  // A control's axis is the x axis of its orientation: identity, +90 deg about z, -90 deg about y.
  const double h = std::sqrt(0.5);
  const double orientations[3][4] = {{0, 0, 0, 1}, {0, 0, h, h}, {0, -h, 0, h}};  // x y z w
  const char* names[3] = {"x", "y", "z"};
  for (int axis = 0; axis < 3; ++axis) {
    for (auto mode : {InteractiveMarkerControl::MOVE_AXIS, InteractiveMarkerControl::ROTATE_AXIS}) {
      if (!editable[mode == InteractiveMarkerControl::MOVE_AXIS ? axis : 3 + axis]) continue;
      InteractiveMarkerControl control;
      control.orientation.x = orientations[axis][0];
      control.orientation.y = orientations[axis][1];
      control.orientation.z = orientations[axis][2];
      control.orientation.w = orientations[axis][3];
      control.interaction_mode = mode;
      // Axes of the parent frame: moving along one changes one field.
      control.orientation_mode = InteractiveMarkerControl::FIXED;
      control.name = std::string(mode == InteractiveMarkerControl::MOVE_AXIS ? "move_" : "rotate_") + names[axis];
      marker.controls.push_back(control);
    }
  }
}

std::string number(double value) {
  std::ostringstream out;
  out.precision(12);
  out << value;
  return out.str();
}
}  // namespace

PoseGizmo::PoseGizmo(interactive_markers::InteractiveMarkerServer& server, FieldWriter writer)
    : server_(server), writer_(std::move(writer)) {}

void PoseGizmo::show(const std::optional<NodeGeometry>& selected) {
  const bool wanted = selected && selected->pose &&
                      std::any_of(selected->pose_fields.begin(), selected->pose_fields.end(), [](bool b) { return b; });
  if (!wanted) {
    if (node_ != 0) {
      server_.erase(kMarkerName);
      server_.applyChanges();
    }
    node_ = 0;
    dragging_ = false;
    return;
  }
  const PoseGoal& goal = *selected->pose;
  const bool same_node = node_ == selected->id && goal.frame == goal_.frame && label_ == selected->label &&
                         editable_ == selected->pose_fields;
  if (same_node) {
    if (dragging_ || goal == goal_) return;
    goal_ = goal;
    std_msgs::Header header;
    header.frame_id = goal.frame;
    server_.setPose(kMarkerName, toPoseMessage(goal), header);
    server_.applyChanges();
    return;
  }
  node_ = selected->id;
  label_ = selected->label;
  editable_ = selected->pose_fields;
  goal_ = goal;
  dragging_ = false;
  InteractiveMarker marker;
  marker.header.frame_id = goal.frame;
  marker.name = kMarkerName;
  // No description: the node's own label, highlighted, already names it.
  marker.scale = 0.25;
  marker.pose = toPoseMessage(goal);
  addAxisControls(marker, editable_);
  server_.insert(
      marker, [this](const visualization_msgs::InteractiveMarkerFeedbackConstPtr& feedback) { onFeedback(feedback); });
  server_.applyChanges();
}

void PoseGizmo::onFeedback(const visualization_msgs::InteractiveMarkerFeedbackConstPtr& feedback) {
  if (node_ == 0 || feedback->marker_name != kMarkerName) return;
  if (!feedback->header.frame_id.empty() && feedback->header.frame_id != goal_.frame) {
    ROS_WARN_STREAM_THROTTLE(2.0, "[behavior panel] gizmo feedback in frame '"
                                      << feedback->header.frame_id << "', expected '" << goal_.frame << "'; ignored");
    return;
  }
  switch (feedback->event_type) {
    case InteractiveMarkerFeedback::MOUSE_DOWN: dragging_ = true; break;
    case InteractiveMarkerFeedback::POSE_UPDATE:
      dragging_ = true;
      if ((ros::WallTime::now() - last_write_).toSec() >= kWritePeriod) writeChanges(feedback->pose);
      break;
    case InteractiveMarkerFeedback::MOUSE_UP:
      writeChanges(feedback->pose);
      dragging_ = false;
      break;
    default: break;
  }
}

void PoseGizmo::writeChanges(const geometry_msgs::Pose& dragged) {
  auto changed = changedPoseFields(goal_, dragged);
  changed.erase(std::remove_if(changed.begin(), changed.end(),
                               [this](const auto& entry) {
                                 for (std::size_t i = 0; i < kPoseFieldNames.size(); ++i)
                                   if (entry.first == kPoseFieldNames[i]) return !editable_[i];
                                 return true;
                               }),
                changed.end());
  if (changed.empty()) return;
  last_write_ = ros::WallTime::now();
  goal_ = withFields(goal_, changed);  // the replica applies the writes at once; do not write them twice
  for (const auto& [field, value] : changed) writer_(node_, field, number(value));
}

}  // namespace rviz_behavior_panel
