#pragma once
// DetectedObject: the frame of one stable persistent detection (a YOLO-style detected object),
// chosen at setup by class and rule, then followed by its id, so "the leftmost ball" stays the
// same ball when the robot moves. Position: the detection's filtered centroid, optionally pushed
// depthOffset further along the camera's line of sight (the centroid of the visible surface lies
// in front of a solid's center: a ball's radius brings it back). Orientation: the world's, since a
// centroid carries none.

#include <cstdint>

#include "scene_objects_plugins/scene_object.h"

namespace scene_objects_plugins {

// The stable detection of class_name that rule picks (nearest the camera, most confident, leftmost
// or rightmost as the camera sees), shared by every object type that starts from a detection.
// Returns "" and sets id, or the reason ("no stable sports_ball detection").
std::string chooseDetection(const SceneView& view, const std::string& class_name, const std::string& rule, double now,
                            std::uint64_t& id);
// The rules chooseDetection knows, for field declarations.
const std::vector<std::string>& detectionRules();

class DetectedObject : public SceneObject {
 public:
  DetectedObject();

  std::string detectionClass;
  std::string rule = "nearest";  // nearest | most_confident | leftmost | rightmost (as the camera sees)
  double depthOffset = 0.0;      // m along the line of sight

  std::string setup(const SceneView& view, double now) override;
  std::string refresh(const SceneView& view, double now) override;

  // The persistent detection followed (0 before setup).
  std::uint64_t detectionId() const { return detection_id_; }

 private:
  std::uint64_t detection_id_ = 0;
};

}  // namespace scene_objects_plugins
