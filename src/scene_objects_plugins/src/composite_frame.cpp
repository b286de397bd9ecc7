#include "scene_objects_plugins/composite_frame.h"

#include <algorithm>
#include <cstdio>

namespace scene_objects_plugins {

using behavior_core::FieldKind;
using behavior_core::Unit;

CompositeFrame::CompositeFrame() {
  fields()
      .declare("mode", &mode)
      .oneOf({"approach", "hybrid"})
      .describe("approach: x from A toward B, short of B; hybrid: position of A, orientation of B.");
  fields().declare("frameA", &frameA).as(FieldKind::FrameName).describe("A scene object, its part, or a frame.");
  fields().declare("frameB", &frameB).as(FieldKind::FrameName).describe("A scene object, its part, or a frame.");
  fields()
      .declare("distance", &distance, Unit::Meters)
      .range(-10.0, 10.0)
      .optional()
      .describe("approach: how far short of B the origin is.");
}

std::string CompositeFrame::setup(const SceneView& view, double now) {
  if (frameA.empty() || frameB.empty()) return "a composite frame needs frameA and frameB";
  return "";
}

std::string CompositeFrame::refresh(const SceneView& view, double now) {
  Eigen::Isometry3d a, b;
  double stamp_a = 0.0, stamp_b = 0.0;
  std::string error = view.lookupFrame(frameA, now, a, stamp_a);
  if (!error.empty()) return "frameA: " + error;
  error = view.lookupFrame(frameB, now, b, stamp_b);
  if (!error.empty()) return "frameB: " + error;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  if (mode == "hybrid") {
    pose.linear() = b.linear();
    pose.translation() = a.translation();
  } else {
    Eigen::Vector3d direction = b.translation() - a.translation();
    direction.z() = 0.0;
    if (direction.norm() < 1e-3) {
      char text[120];
      std::snprintf(text, sizeof(text), "'%s' and '%s' are %.4f m apart on the floor: no approach direction",
                    frameA.c_str(), frameB.c_str(), direction.norm());
      return text;
    }
    direction.normalize();
    const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
    pose.linear().col(0) = direction;
    pose.linear().col(1) = z.cross(direction);
    pose.linear().col(2) = z;
    pose.translation() = b.translation() - distance * direction;
  }
  setFrames({{"", pose}}, std::min(stamp_a, stamp_b));
  return "";
}

}  // namespace scene_objects_plugins
