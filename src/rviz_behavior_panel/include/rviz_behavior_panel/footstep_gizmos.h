#pragma once
// One planar gizmo per footstep of the selected walk (move x, y; turn about z, in its parentFrame).
// Releasing one writes the whole `footsteps` field with that step moved: one CRDT write per drag,
// the same path as the inspector's. Feedback runs on the global callback queue (rviz's UI thread).

#include <string>
#include <vector>

#include <visualization_msgs/InteractiveMarkerFeedback.h>

#include "rviz_behavior_panel/authoring_geometry.h"
#include "rviz_behavior_panel/pose_gizmo.h"

namespace rviz_behavior_panel {

class FootstepGizmos {
 public:
  FootstepGizmos(interactive_markers::InteractiveMarkerServer& server, PoseGizmo::FieldWriter writer);

  // The selected node's geometry; no footsteps (or none selected): no footstep gizmos. Follows
  // edits made elsewhere unless a step is being dragged.
  void show(const std::optional<NodeGeometry>& selected);
  static std::string markerName(std::size_t index) { return "footstep_" + std::to_string(index + 1); }

 private:
  void onFeedback(std::size_t index, const visualization_msgs::InteractiveMarkerFeedbackConstPtr& feedback);
  void eraseFrom(std::size_t first);

  interactive_markers::InteractiveMarkerServer& server_;
  PoseGizmo::FieldWriter writer_;
  behavior_core::NodeId node_ = 0;
  std::string frame_;
  std::vector<FootstepGoal> steps_;
  bool dragging_ = false;
};

}  // namespace rviz_behavior_panel
