#pragma once
// CompositeFrame: a perception-less frame derived from two frames A and B (scene objects, their
// parts, or any other frame such as the robot's), recomputed whenever they move:
// - approach: x level (z up) from A toward B, origin `distance` short of B along that direction,
//   at B's height: a stance to walk to that faces the object without running into it;
// - hybrid: position of A, orientation of B (an ajar door: stand as the door frame, at the handle).
// Composites may derive from composites. The frame is as fresh as its older source.

#include "scene_objects_plugins/scene_object.h"

namespace scene_objects_plugins {

class CompositeFrame : public SceneObject {
 public:
  CompositeFrame();

  std::string mode = "approach";  // approach | hybrid
  std::string frameA;
  std::string frameB;
  double distance = 0.5;  // m short of B (approach)

  std::string setup(const SceneView& view, double now) override;
  std::string refresh(const SceneView& view, double now) override;
  std::vector<std::string> sourceFrames() const override { return {frameA, frameB}; }
};

}  // namespace scene_objects_plugins
