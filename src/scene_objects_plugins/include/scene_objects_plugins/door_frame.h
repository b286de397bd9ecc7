#pragma once
// DoorFrame: the frame around a Door (paper, "Door Frame Object"): the doorway's plane, push or
// pull, and the open angle, from the Door's frames (its mechanism and hinge) and the live cloud.
//  - The latch-side post: a vertical capsule on a circle about the hinge, `postOffset` beyond the
//    panel's latch edge (the mechanism plus `mechanismInset`), from `capsuleBelow` under to
//    `capsuleAbove` over the mechanism's height, swept from the panel's bearing in `sweepStepDeg`
//    steps alternately either way, at most `maxSweepDeg`, until it holds `minPostPoints`; the post
//    is the median of those points, and the door frame's plane runs from the hinge through it.
//  - The open angle: the panel's bearing from that plane. Clearly open (`openThresholdDeg`): pull
//    when the panel swung toward the camera, push when away. Closed: the recess check: the points
//    over the hinge post (`recessPostOffset` beyond the hinge along the plane) lie in front of the
//    panel's face on the push side (the panel is inset between the posts) and flush with it on
//    the pull side; push when their median is `recessDepth` or more in front.
// Frame scene/<name>: the doorway, at the middle of the panel's width on the frame's plane, at the
// mechanism's height, x through the doorway away from the camera, z up (closed: the panel's own
// plane, which the visible faces of a post bias less). Parts hinge and latch_post, same axes.
#include <string>
#include <vector>

#include "scene_objects_plugins/scene_object.h"

namespace scene_objects_plugins {

class DoorFrameObject : public SceneObject {
 public:
  DoorFrameObject();

  std::string door;                               // the Door object it extends
  double mechanismInset = 0.075;                  // m from the mechanism to the panel's latch edge
  double postOffset = 0.06;                       // m beyond the latch edge: the capsule's circle
  double capsuleRadius = 0.06;                    // m
  double capsuleBelow = 0.6, capsuleAbove = 0.5;  // m under and over the mechanism's height
  double sweepStepDeg = 5.0, maxSweepDeg = 90.0;
  int minPostPoints = 150;
  double openThresholdDeg = 10.0;
  double recessPostOffset = 0.05;  // m beyond the hinge: over the hinge post
  double recessDepth = 0.04;       // m in front of the face
  int minRecessPoints = 20;

  std::string setup(const SceneView& view, double now) override;
  std::string refresh(const SceneView& view, double now) override;
  std::vector<std::string> sourceFrames() const override { return {door}; }
  std::string summary() const override;
  // "kind": push | pull; "hinge_side": left | right; "open_deg"; "open": true | false.
  std::string property(const std::string& key) const override;

 private:
  bool push_ = false;
  double open_deg_ = 0.0;
  std::string hinge_side_;
};

}  // namespace scene_objects_plugins
