#include "scene_objects_plugins/selected_goal_markers.h"

#include <algorithm>

namespace scene_objects_plugins {

namespace {
Eigen::Isometry3d toEigen(const geometry_msgs::Pose& pose) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  Eigen::Quaterniond q(pose.orientation.w, pose.orientation.x, pose.orientation.y, pose.orientation.z);
  // rviz takes an all-zero quaternion as the identity; any other is normalized.
  out.linear() = q.norm() < 1e-9 ? Eigen::Matrix3d::Identity() : q.normalized().toRotationMatrix();
  return out;
}

bool kindOf(int type, OverlayGoalPart::Kind& kind) {
  using visualization_msgs::Marker;
  switch (type) {
    case Marker::ARROW: kind = OverlayGoalPart::Kind::Arrow; return true;
    case Marker::CUBE: kind = OverlayGoalPart::Kind::Box; return true;
    case Marker::SPHERE: kind = OverlayGoalPart::Kind::Sphere; return true;
    case Marker::CYLINDER: kind = OverlayGoalPart::Kind::Cylinder; return true;
    case Marker::LINE_STRIP: kind = OverlayGoalPart::Kind::LineStrip; return true;
    case Marker::TEXT_VIEW_FACING: kind = OverlayGoalPart::Kind::Text; return true;
    default: return false;
  }
}
}  // namespace

void SelectedGoalMarkers::apply(const visualization_msgs::MarkerArray& update) {
  using visualization_msgs::Marker;
  for (const auto& marker : update.markers) {
    const std::pair<std::string, int> key(marker.ns, marker.id);
    if (marker.action == Marker::DELETEALL)
      markers_.clear();
    else if (marker.action == Marker::DELETE)
      markers_.erase(key);
    else
      markers_[key] = marker;
  }
}

std::vector<OverlayGoalPart> SelectedGoalMarkers::parts(const CameraFrameLookup& lookup, std::size_t* skipped) const {
  std::vector<OverlayGoalPart> parts;
  std::size_t left_out = 0;
  std::map<std::string, std::pair<bool, Eigen::Isometry3d>> frames;  // one lookup per frame
  for (const auto& [key, marker] : markers_) {
    OverlayGoalPart part;
    if (!kindOf(marker.type, part.kind)) {
      ++left_out;
      continue;
    }
    auto found = frames.find(marker.header.frame_id);
    if (found == frames.end()) {
      Eigen::Isometry3d frame_in_camera;
      const bool known = lookup && lookup(marker.header.frame_id, frame_in_camera);
      found = frames.emplace(marker.header.frame_id, std::make_pair(known, frame_in_camera)).first;
    }
    if (!found->second.first) continue;
    part.pose_in_camera = found->second.second * toEigen(marker.pose);
    part.scale = Eigen::Vector3d(marker.scale.x, marker.scale.y, marker.scale.z);
    for (const auto& p : marker.points) part.points.emplace_back(p.x, p.y, p.z);
    // Opaque in the image: rviz's translucency would vanish on the camera's colors.
    auto channel = [](float value) { return 255.0 * std::clamp(static_cast<double>(value), 0.0, 1.0); };
    part.color = cv::Scalar(channel(marker.color.b), channel(marker.color.g), channel(marker.color.r));
    part.text = marker.text;
    parts.push_back(std::move(part));
  }
  if (skipped) *skipped = left_out;
  return parts;
}

}  // namespace scene_objects_plugins
