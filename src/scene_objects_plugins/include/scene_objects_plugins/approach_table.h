#pragma once
// ApproachTable: a table's near edge from the point cloud and the robot's feet alone, no detector
// (paper, "Approach Table Object"). Two vertical capsules, `lateral` left and right of the mid-feet
// frame, from knee to chest height above the feet, step forward from `start` until each holds
// `minPoints` points or `range` is reached. Where a capsule stops, the edge point is the near
// end of its points (a low percentile of their distance ahead, after each point is slid along its
// camera ray onto the table top's height, which removes the stereo noise along the ray). The frame:
// origin between the two edge points at the feet's height, x across the edge away from the robot
// (squared to the edge), z up; parts left_edge and right_edge at the edge points on the top. It
// recomputes once per new cloud.
#include <string>

#include "scene_objects_plugins/scene_object.h"

namespace scene_objects_plugins {

class ApproachTable : public SceneObject {
 public:
  ApproachTable();

  std::string leftFoot = "left_sole_frame";  // tf2 frames of the soles; mid-feet between them
  std::string rightFoot = "right_sole_frame";
  double lateral = 0.3;  // m, each capsule's axis from the mid-feet x axis
  double radius = 0.05;  // m
  double bottom = 0.45;  // m above the feet: knee height
  double top = 1.2;      // m above the feet: below the chest
  double start = 0.3;    // m ahead of the feet, clear of the robot's own hands
  double range = 2.5;    // m ahead, the search's end
  double step = 0.02;    // m
  int minPoints = 300;   // the paper's, for an HD720 cloud; a 320x180 cloud holds about 1/16

  std::string setup(const SceneView& view, double now) override;
  std::string refresh(const SceneView& view, double now) override;
};

}  // namespace scene_objects_plugins
