#pragma once
// The panel's 3D authoring scene over ROS: turns the replica's tree into the markers rviz's
// MarkerArray display shows (only what changed is sent; a display that subscribes later gets
// everything at once), publishes the selected node's markers on their own (for the first-person
// overlay), and keeps the pose gizmo and the footstep gizmos on the selected node.
// Called on the UI thread.

#include <functional>
#include <memory>
#include <string>

#include <ros/ros.h>

#include "rviz_behavior_panel/footstep_gizmos.h"
#include "rviz_behavior_panel/pose_gizmo.h"
#include "rviz_behavior_panel/scene_markers.h"

namespace rviz_behavior_panel {

struct SceneOptions {
  std::string marker_topic = "/behavior_markers";  // empty: no markers
  std::string gizmo_topic = "/behavior_gizmo";     // empty: no gizmo
  // The selected node's markers alone (latched; the robot's first-person overlay draws them); empty: none.
  std::string selected_topic = "/behavior_selected_goal";
  FrameLookup frame_lookup;                  // relates frames for execute-after arrows
  std::function<std::string()> fixed_frame;  // the view's frame; "world" when unset
};

class ScenePublisher {
 public:
  ScenePublisher(ros::NodeHandle& handle, const SceneOptions& options, PoseGizmo::FieldWriter writer);
  ~ScenePublisher();

  void update(const behavior_core::BehaviorTree& tree, behavior_core::NodeId selected);
  const SceneMarkers& markers() const { return markers_; }

 private:
  SceneOptions options_;
  SceneMarkers markers_;
  ros::Publisher publisher_;
  ros::Publisher selected_publisher_;
  visualization_msgs::MarkerArray selected_sent_;  // what selected_publisher_ sent last
  std::unique_ptr<interactive_markers::InteractiveMarkerServer> server_;
  std::unique_ptr<PoseGizmo> gizmo_;
  std::unique_ptr<FootstepGizmos> footsteps_;
};

}  // namespace rviz_behavior_panel
