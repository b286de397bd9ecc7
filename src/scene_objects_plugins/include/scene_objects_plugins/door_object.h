#pragma once
// Door: a door panel and its mechanism (lever, knob or push bar) from two persistent detections
// and the depth points under their masks (paper, "Door Panel Object"). At setup it takes the
// mechanism detection by rule and the panel detection nearest to it, and follows both by id.
// Each refresh fits the panel's approach face with RANSAC (PCL), squared to the vertical, then:
//  - frame scene/<name> (the mechanism): on the face plane at the mechanism, x the face's normal
//    toward the camera, z up. For a lever (`mechanismPoint: rose`) the origin is its spindle: at
//    the height of the handle's middle (the middle of its extremes: a camera above sees its top
//    more than its underside) and, along the face, at the middle of the rose's top cap (the round
//    plate behind the handle, centered on the spindle, above the handle). A lever points back
//    toward the hinge from its spindle, so the centroid of its points lies off the turning axis;
//    `centroid` takes the points' median (a knob, a push bar).
//  - part hinge: on the face plane at the mechanism's height, at the panel points' far edge on
//    the hinge side (the side of the panel's centroid from the mechanism); part panel: the panel's
//    centroid on the face plane. Both with the mechanism frame's axes.
// hingeSide() says which side the hinge is on as the camera sees the door: "left" or "right".
// While the door is live (not frozen) and its panel turns, every 2 deg of turn keeps the panel's
// points (a subsample) and the hinge fit (hinge_fit.h, Ceres) places the hinge axis and the open
// angle over them: part hinge_axis (on the axis at the mechanism's height, the axes of the panel
// as first seen) and part leaf (same origin, turned with this image's face: its yaw in hinge_axis
// is the open angle), once the panel has turned 5 deg. Frozen, it keeps what it had.
#include <cstdint>
#include <deque>
#include <string>

#include "scene_objects_plugins/hinge_fit.h"
#include "scene_objects_plugins/scene_object.h"

namespace scene_objects_plugins {

class DoorObject : public SceneObject {
 public:
  DoorObject();

  std::string mechanismClass = "door_lever";  // door_lever | door_knob | push_bar
  std::string panelClass = "door_panel";
  std::string rule = "nearest";         // of the mechanisms: nearest | most_confident | leftmost | rightmost
  std::string mechanismPoint = "rose";  // rose | centroid
  double planeThreshold = 0.04;         // m: RANSAC inlier distance (stereo noise grows with depth)
  int minPanelPoints = 200;
  bool trackHinge = true;

  std::string setup(const SceneView& view, double now) override;
  std::string refresh(const SceneView& view, double now) override;
  std::string summary() const override { return hinge_side_.empty() ? "" : "hinge on the " + hinge_side_; }

  const std::string& hingeSide() const { return hinge_side_; }
  std::uint64_t mechanismId() const { return mechanism_id_; }
  std::uint64_t panelId() const { return panel_id_; }

 private:
  std::uint64_t mechanism_id_ = 0, panel_id_ = 0;
  std::string hinge_side_;
  MaskPointsInWorld fitted_panel_, fitted_mechanism_;  // the points the frames come from
  // The hinge fit: the panel as first seen, then a frame per 2 deg it turned (the widest spread).
  void trackPanel(const MaskPointsInWorld& panel, double normal_yaw, double stamp, const Eigen::Vector2d& edge);
  std::deque<PanelObservation> swing_;
  bool hinge_fitted_ = false;  // hinge_ holds a fit
  HingeFitResult hinge_;
};

}  // namespace scene_objects_plugins
