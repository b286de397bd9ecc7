#include "rviz_behavior_panel/footstep_gizmos.h"

#include <cmath>

#include <interactive_markers/interactive_marker_server.h>

#include "rviz_behavior_panel/gizmo_pose.h"

namespace rviz_behavior_panel {

using visualization_msgs::InteractiveMarker;
using visualization_msgs::InteractiveMarkerControl;
using visualization_msgs::InteractiveMarkerFeedback;

namespace {
// Move along the parent frame's x and y, turn about its z: a sole stays on its ground plane.
void addPlanarControls(InteractiveMarker& marker) {
  const double h = std::sqrt(0.5);
  struct Axis {
    const char* name;
    double x, y, z, w;
    int mode;
  };
  const Axis axes[] = {{"move_x", 0, 0, 0, 1, InteractiveMarkerControl::MOVE_AXIS},
                       {"move_y", 0, 0, h, h, InteractiveMarkerControl::MOVE_AXIS},
                       {"rotate_z", 0, -h, 0, h, InteractiveMarkerControl::ROTATE_AXIS}};
  for (const Axis& axis : axes) {
    InteractiveMarkerControl control;
    control.name = axis.name;
    control.orientation.x = axis.x;
    control.orientation.y = axis.y;
    control.orientation.z = axis.z;
    control.orientation.w = axis.w;
    control.interaction_mode = axis.mode;
    control.orientation_mode = InteractiveMarkerControl::FIXED;
    marker.controls.push_back(control);
  }
}
}  // namespace

FootstepGizmos::FootstepGizmos(interactive_markers::InteractiveMarkerServer& server, PoseGizmo::FieldWriter writer)
    : server_(server), writer_(std::move(writer)) {}

void FootstepGizmos::eraseFrom(std::size_t first) {
  for (std::size_t i = first; i < steps_.size(); ++i) server_.erase(markerName(i));
}

void FootstepGizmos::show(const std::optional<NodeGeometry>& selected) {
  if (!selected || selected->footsteps.empty()) {
    if (!steps_.empty()) {
      eraseFrom(0);
      server_.applyChanges();
    }
    steps_.clear();
    node_ = 0;
    dragging_ = false;
    return;
  }
  if (dragging_ && node_ == selected->id) return;
  if (node_ == selected->id && frame_ == selected->footstep_frame && steps_ == selected->footsteps) return;
  if (selected->footsteps.size() < steps_.size()) eraseFrom(selected->footsteps.size());
  node_ = selected->id;
  frame_ = selected->footstep_frame;
  steps_ = selected->footsteps;
  dragging_ = false;
  for (std::size_t i = 0; i < steps_.size(); ++i) {
    InteractiveMarker marker;
    marker.header.frame_id = frame_;
    marker.name = markerName(i);
    marker.scale = 0.2;
    marker.pose = toPoseMessage(steps_[i]);
    addPlanarControls(marker);
    server_.insert(marker, [this, i](const visualization_msgs::InteractiveMarkerFeedbackConstPtr& feedback) {
      onFeedback(i, feedback);
    });
  }
  server_.applyChanges();
}

void FootstepGizmos::onFeedback(std::size_t index,
                                const visualization_msgs::InteractiveMarkerFeedbackConstPtr& feedback) {
  if (node_ == 0 || index >= steps_.size()) return;
  if (!feedback->header.frame_id.empty() && feedback->header.frame_id != frame_) return;  // see PoseGizmo
  if (feedback->event_type == InteractiveMarkerFeedback::MOUSE_DOWN ||
      feedback->event_type == InteractiveMarkerFeedback::POSE_UPDATE) {
    dragging_ = true;
    return;
  }
  if (feedback->event_type != InteractiveMarkerFeedback::MOUSE_UP) return;
  dragging_ = false;
  auto moved = movedFootstepsJson(steps_, index, feedback->pose);
  if (moved) writer_(node_, "footsteps", *moved);
}

}  // namespace rviz_behavior_panel
