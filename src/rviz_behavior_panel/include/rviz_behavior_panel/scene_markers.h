#pragma once
// The authoring scene as rviz markers, built from NodeGeometry: axis triads and a translucent hand
// for pose goals, sole-sized numbered boxes for footsteps (left red, right green), an arrow and a
// helix for screw motions, translucent spheres and capsules for shape volumes, a small triad with its name for every
// referenced frame, and arrows from each leaf to the leaf it executes after. Every marker is in the frame its field
// names (header.frame_id, stamp 0, frame-locked), so rviz places it through tf. No ROS node, no Qt.

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include <tf2/LinearMath/Transform.h>
#include <visualization_msgs/MarkerArray.h>

#include "rviz_behavior_panel/authoring_geometry.h"

namespace rviz_behavior_panel {

// The pose of frame `source` in frame `target`; false when tf does not know it (yet).
using FrameLookup = std::function<bool(const std::string& target, const std::string& source, tf2::Transform& out)>;

// Namespaces: one per node ("node/<id>"), plus these two.
std::string nodeNamespace(behavior_core::NodeId id);
constexpr const char* kFramesNamespace = "frames";
constexpr const char* kExecuteAfterNamespace = "execute_after";

// One node's markers, ids from 0.
std::vector<visualization_msgs::Marker> nodeMarkers(const NodeGeometry& geometry);
// The selected node's markers alone, for views other than rviz's 3D one (the robot's first-person
// overlay): DELETEALL first, so each message replaces the last selection; then the node's markers
// in namespace "selected". No selected node (or one without geometry): DELETEALL alone.
visualization_msgs::MarkerArray selectedGoalMarkers(const std::optional<NodeGeometry>& selected);
// A triad and the name at the origin of each frame.
std::vector<visualization_msgs::Marker> frameMarkers(const std::vector<std::string>& frames);
// From the leaf waited for to the waiting one, in the waiting leaf's frame (lookup bridges frames;
// a link whose frames tf cannot relate is left out).
std::vector<visualization_msgs::Marker> dependencyArrows(const std::vector<NodeGeometry>& scene,
                                                         const FrameLookup& lookup);

// Remembers what was published and turns each new scene into the changes only: markers that are new
// or differ (ADD) and markers that are gone (DELETE). Unchanged nodes are not rebuilt.
class SceneMarkers {
 public:
  using Key = std::pair<std::string, int>;  // namespace, id

  // fixed_frame: the frame the scene is viewed in; it gets no frame triad of its own.
  visualization_msgs::MarkerArray update(const std::vector<NodeGeometry>& scene, const FrameLookup& lookup,
                                         const std::string& fixed_frame);
  // Deletes everything published.
  visualization_msgs::MarkerArray clear();
  // What rviz shows after every update so far.
  const std::map<Key, visualization_msgs::Marker>& shown() const { return shown_; }

 private:
  void replaceNamespace(const std::string& ns, std::vector<visualization_msgs::Marker> markers,
                        visualization_msgs::MarkerArray& changes);

  std::unordered_map<behavior_core::NodeId, NodeGeometry> built_;
  std::map<std::string, int> count_;  // markers per namespace
  std::map<Key, visualization_msgs::Marker> shown_;
};

}  // namespace rviz_behavior_panel
