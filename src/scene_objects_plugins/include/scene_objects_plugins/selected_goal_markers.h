#pragma once
// The operator's selected action as the behavior panel publishes it (its markers on the panel's
// selected-goal topic, a MarkerArray that starts with DELETEALL), kept as the latest set and
// turned into overlay goal parts in the camera's frame. Message types only, no ros/ros.h.

#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>
#include <visualization_msgs/MarkerArray.h>

#include "scene_objects_plugins/scene_overlay.h"

namespace scene_objects_plugins {

// The pose of frame `frame` in the camera's optical frame; false when tf2 cannot tell.
using CameraFrameLookup = std::function<bool(const std::string& frame, Eigen::Isometry3d& frame_in_camera)>;

class SelectedGoalMarkers {
 public:
  // DELETEALL clears, DELETE removes one (namespace, id), ADD (and MODIFY) replaces it.
  void apply(const visualization_msgs::MarkerArray& update);
  // The parts of every kept marker whose frame the lookup knows; markers of a kind the overlay
  // does not draw (meshes, points, triangle lists) are left out and counted in `skipped`.
  std::vector<OverlayGoalPart> parts(const CameraFrameLookup& lookup, std::size_t* skipped = nullptr) const;
  std::size_t size() const { return markers_.size(); }

 private:
  std::map<std::pair<std::string, int>, visualization_msgs::Marker> markers_;
};

}  // namespace scene_objects_plugins
