#include "rviz_behavior_panel/scene_publisher.h"

#include <interactive_markers/interactive_marker_server.h>
#include <visualization_msgs/MarkerArray.h>

namespace rviz_behavior_panel {

ScenePublisher::ScenePublisher(ros::NodeHandle& handle, const SceneOptions& options, PoseGizmo::FieldWriter writer)
    : options_(options) {
  if (!options_.marker_topic.empty()) {
    // Updates carry changes only, so a display that connects late is sent the whole scene.
    publisher_ = handle.advertise<visualization_msgs::MarkerArray>(
        options_.marker_topic, 10, [this](const ros::SingleSubscriberPublisher& subscriber) {
          visualization_msgs::MarkerArray all;
          for (const auto& entry : markers_.shown()) all.markers.push_back(entry.second);
          if (!all.markers.empty()) subscriber.publish(all);
        });
  }
  if (!options_.selected_topic.empty())
    selected_publisher_ = handle.advertise<visualization_msgs::MarkerArray>(options_.selected_topic, 1, true);
  if (!options_.gizmo_topic.empty()) {
    server_ = std::make_unique<interactive_markers::InteractiveMarkerServer>(options_.gizmo_topic);
    gizmo_ = std::make_unique<PoseGizmo>(*server_, writer);
    footsteps_ = std::make_unique<FootstepGizmos>(*server_, writer);
  }
}

ScenePublisher::~ScenePublisher() {
  footsteps_.reset();
  gizmo_.reset();
  if (selected_publisher_ && selected_sent_.markers.size() > 1) selected_publisher_.publish(selectedGoalMarkers({}));
  if (publisher_) {
    visualization_msgs::MarkerArray gone = markers_.clear();
    if (!gone.markers.empty()) publisher_.publish(gone);
  }
}

void ScenePublisher::update(const behavior_core::BehaviorTree& tree, behavior_core::NodeId selected) {
  const std::string fixed = options_.fixed_frame ? options_.fixed_frame() : std::string("world");
  std::vector<NodeGeometry> scene = readSceneGeometry(tree, selected, fixed);
  std::optional<NodeGeometry> chosen;
  for (const auto& geometry : scene)
    if (geometry.id == selected) chosen = geometry;
  if (gizmo_) {
    gizmo_->show(chosen);
    footsteps_->show(chosen);
  }
  if (selected_publisher_) {
    visualization_msgs::MarkerArray goal = selectedGoalMarkers(chosen);
    if (goal.markers != selected_sent_.markers) {  // updates come at the tree's rate; send changes only
      selected_publisher_.publish(goal);
      selected_sent_ = std::move(goal);
    }
  }
  if (!publisher_) return;
  visualization_msgs::MarkerArray changes = markers_.update(scene, options_.frame_lookup, fixed);
  if (!changes.markers.empty()) publisher_.publish(changes);
}

}  // namespace rviz_behavior_panel
