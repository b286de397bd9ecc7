#pragma once
// The 6-DoF interactive marker on the selected node's pose goal. Dragging it writes x, y, z,
// rollDeg, pitchDeg, yawDeg (relative to parentFrame) through the same writer the inspector uses,
// one write per changed field, throttled while dragging and once more on mouse-up, so a drag
// merges like any other CRDT edit. Only the fields the node declares get a control (a walk's goal
// stance: move x, y and turn about z). Feedback runs on the global callback queue (rviz's UI thread).

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <ros/time.h>
#include <visualization_msgs/InteractiveMarkerFeedback.h>

#include "rviz_behavior_panel/authoring_geometry.h"

namespace interactive_markers {
class InteractiveMarkerServer;
}

namespace rviz_behavior_panel {

class PoseGizmo {
 public:
  using FieldWriter =
      std::function<void(behavior_core::NodeId, const std::string& field, const std::string& value_json)>;
  static constexpr const char* kMarkerName = "pose_gizmo";

  // server: the panel's interactive marker server (its topics are <ns>/update, /feedback, ...).
  PoseGizmo(interactive_markers::InteractiveMarkerServer& server, FieldWriter writer);

  // The selected node's geometry (nullopt or no pose goal: no gizmo). Follows edits made elsewhere
  // unless the operator is dragging.
  void show(const std::optional<NodeGeometry>& selected);

 private:
  void onFeedback(const visualization_msgs::InteractiveMarkerFeedbackConstPtr& feedback);
  void writeChanges(const geometry_msgs::Pose& dragged);

  interactive_markers::InteractiveMarkerServer& server_;
  FieldWriter writer_;
  behavior_core::NodeId node_ = 0;
  std::string label_;
  PoseGoal goal_;
  std::array<bool, 6> editable_{};  // the pose fields the node declares
  bool dragging_ = false;
  ros::WallTime last_write_;
};

}  // namespace rviz_behavior_panel
