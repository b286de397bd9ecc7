#include "scene_objects_plugins/detected_object.h"

#include <cmath>
#include <limits>

namespace scene_objects_plugins {

using behavior_core::Unit;

const std::vector<std::string>& detectionRules() {
  static const std::vector<std::string> rules{"nearest", "most_confident", "leftmost", "rightmost"};
  return rules;
}

std::string chooseDetection(const SceneView& view, const std::string& class_name, const std::string& rule, double now,
                            std::uint64_t& id) {
  const auto candidates = view.detections().stable(now, class_name);
  if (candidates.empty()) return "no stable " + class_name + " detection";
  Eigen::Isometry3d camera = Eigen::Isometry3d::Identity();
  const bool has_camera = view.viewpoint(camera);
  if (rule != "most_confident" && !has_camera) return "no camera viewpoint yet to choose the " + rule + " detection";
  const double window = view.detections().params().history_window;
  // Lower is better for every rule.
  auto score = [&](const PersistentDetection& d) {
    const Eigen::Vector3d in_camera = camera.inverse() * d.position;
    if (rule == "nearest") return in_camera.norm();
    if (rule == "most_confident") return -d.meanConfidence(now, window);
    const double bearing = std::atan2(in_camera.x(), in_camera.z());  // optical x points right
    return rule == "leftmost" ? bearing : -bearing;
  };
  const PersistentDetection* best = nullptr;
  double best_score = std::numeric_limits<double>::infinity();
  for (const auto* candidate : candidates) {
    double s = score(*candidate);
    if (best == nullptr || s < best_score) {
      best = candidate;
      best_score = s;
    }
  }
  id = best->id;
  return "";
}

DetectedObject::DetectedObject() {
  fields().declare("detectionClass", &detectionClass).describe("The detector's class, e.g. sports_ball.");
  fields()
      .declare("rule", &rule)
      .oneOf(detectionRules())
      .optional()
      .describe("Which stable detection of the class: nearest the camera, most confident, or by bearing.");
  fields()
      .declare("depthOffset", &depthOffset, Unit::Meters)
      .range(0.0, 1.0)
      .optional()
      .describe("Pushes the centroid this far along the line of sight (a ball: its radius).");
}

std::string DetectedObject::setup(const SceneView& view, double now) {
  return chooseDetection(view, detectionClass, rule, now, detection_id_);
}

std::string DetectedObject::refresh(const SceneView& view, double) {
  const PersistentDetection* detection = view.detections().find(detection_id_);
  if (detection == nullptr) {
    return "its " + detectionClass + " detection #" + std::to_string(detection_id_) + " is lost";
  }
  Eigen::Vector3d position = detection->position;
  Eigen::Isometry3d camera;
  if (depthOffset > 0.0 && view.viewpoint(camera)) {
    const Eigen::Vector3d ray = position - camera.translation();
    if (ray.norm() > 1e-6) position += depthOffset * ray.normalized();
  }
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = position;
  setFrames({{"", pose}}, detection->last_seen);
  return "";
}

}  // namespace scene_objects_plugins
