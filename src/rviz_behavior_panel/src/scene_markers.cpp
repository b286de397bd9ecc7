#include "rviz_behavior_panel/scene_markers.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <tf2/LinearMath/Quaternion.h>

namespace rviz_behavior_panel {

using visualization_msgs::Marker;

namespace {

constexpr double kDegrees = M_PI / 180.0;
constexpr double kHelixRadius = 0.12;  // nominal: the hand's real offset from the axis is known only on the robot
constexpr int kHelixSegments = 48;

struct Color {
  float r, g, b, a;
};
const Color kIdle{0.78f, 0.78f, 0.84f, 1.0f};
const Color kNext{0.25f, 0.65f, 1.0f, 1.0f};
const Color kExecuting{0.2f, 0.9f, 0.3f, 1.0f};
const Color kFailed{1.0f, 0.2f, 0.2f, 1.0f};
const Color kSelected{1.0f, 0.85f, 0.1f, 1.0f};
const Color kLeftFoot{0.85f, 0.3f, 0.3f, 1.0f};
const Color kRightFoot{0.3f, 0.75f, 0.35f, 1.0f};
const Color kScrewAxis{1.0f, 0.6f, 0.1f, 1.0f};
const Color kHelix{0.75f, 0.45f, 1.0f, 1.0f};
const Color kVolume{0.3f, 0.85f, 0.95f, 0.3f};

Color statusColor(const NodeGeometry& geometry) {
  switch (geometry.status) {
    case GeometryStatus::Failed: return kFailed;
    case GeometryStatus::Executing: return kExecuting;
    case GeometryStatus::Next: return kNext;
    case GeometryStatus::Idle: break;
  }
  return geometry.selected ? kSelected : kIdle;
}
Color withAlpha(Color color, float alpha) {
  color.a = alpha;
  return color;
}
// Goals the operator must see where the robot is going: the selected and the executing (or failed) action.
bool drawnAsGoal(const NodeGeometry& geometry) {
  return geometry.selected || geometry.status == GeometryStatus::Executing || geometry.status == GeometryStatus::Failed;
}

tf2::Transform toTransform(double x, double y, double z, double roll_deg, double pitch_deg, double yaw_deg) {
  tf2::Quaternion rotation;
  rotation.setRPY(roll_deg * kDegrees, pitch_deg * kDegrees, yaw_deg * kDegrees);
  return tf2::Transform(rotation, tf2::Vector3(x, y, z));
}

Marker base(const std::string& frame, int type, const Color& color) {
  Marker marker;
  marker.header.frame_id = frame;
  marker.action = Marker::ADD;
  marker.type = type;
  marker.frame_locked = true;  // follows the frame as tf moves it
  marker.pose.orientation.w = 1.0;
  marker.color.r = color.r;
  marker.color.g = color.g;
  marker.color.b = color.b;
  marker.color.a = color.a;
  return marker;
}
void setPose(Marker& marker, const tf2::Transform& pose) {
  const tf2::Vector3& p = pose.getOrigin();
  tf2::Quaternion q = pose.getRotation();
  marker.pose.position.x = p.x();
  marker.pose.position.y = p.y();
  marker.pose.position.z = p.z();
  marker.pose.orientation.x = q.x();
  marker.pose.orientation.y = q.y();
  marker.pose.orientation.z = q.z();
  marker.pose.orientation.w = q.w();
}
geometry_msgs::Point point(const tf2::Vector3& v) {
  geometry_msgs::Point p;
  p.x = v.x();
  p.y = v.y();
  p.z = v.z();
  return p;
}

Marker box(const std::string& frame, const tf2::Transform& pose, double sx, double sy, double sz, const Color& color) {
  Marker marker = base(frame, Marker::CUBE, color);
  setPose(marker, pose);
  marker.scale.x = sx;
  marker.scale.y = sy;
  marker.scale.z = sz;
  return marker;
}
Marker text(const std::string& frame, const tf2::Vector3& at, const std::string& content, double height,
            const Color& color) {
  Marker marker = base(frame, Marker::TEXT_VIEW_FACING, color);
  setPose(marker, tf2::Transform(tf2::Quaternion::getIdentity(), at));
  marker.scale.z = height;
  marker.text = content;
  return marker;
}
// Arrow between two points (scale: shaft diameter, head diameter, head length).
Marker arrow(const std::string& frame, const tf2::Vector3& from, const tf2::Vector3& to, double shaft,
             const Color& color) {
  Marker marker = base(frame, Marker::ARROW, color);
  marker.points = {point(from), point(to)};
  marker.scale.x = shaft;
  marker.scale.y = shaft * 2.5;
  marker.scale.z = shaft * 3.5;
  return marker;
}
// x red, y green, z blue.
void triad(std::vector<Marker>& out, const std::string& frame, const tf2::Transform& pose, double length, double shaft,
           float alpha) {
  const tf2::Vector3 origin = pose.getOrigin();
  const tf2::Matrix3x3& axes = pose.getBasis();
  const Color colors[] = {{1, 0.15f, 0.15f, alpha}, {0.15f, 0.9f, 0.15f, alpha}, {0.2f, 0.35f, 1, alpha}};
  for (int axis = 0; axis < 3; ++axis)
    out.push_back(arrow(frame, origin, origin + axes.getColumn(axis) * length, shaft, colors[axis]));
}

// Palm behind the goal point, fingers reaching forward along x to it, thumb to the side.
void hand(std::vector<Marker>& out, const std::string& frame, const tf2::Transform& pose,
          const NodeGeometry& geometry) {
  const Color color = withAlpha(statusColor(geometry), 0.45f);
  auto part = [&](double x, double y, double z, double sx, double sy, double sz) {
    out.push_back(
        box(frame, pose * tf2::Transform(tf2::Quaternion::getIdentity(), tf2::Vector3(x, y, z)), sx, sy, sz, color));
  };
  part(-0.075, 0, 0, 0.03, 0.085, 0.095);
  for (double z : {-0.03, 0.0, 0.03}) part(-0.025, 0, z, 0.07, 0.02, 0.02);
  part(-0.05, geometry.side == "right" ? 0.055 : -0.055, 0, 0.045, 0.02, 0.02);
}

// A translucent sphere, or a capsule along the pose's z (a cylinder and two half-sphere caps).
void volume(std::vector<Marker>& out, const std::string& frame, const tf2::Transform& pose,
            const NodeGeometry& geometry) {
  const ShapeVolume& shape = *geometry.shape;
  const Color color =
      geometry.status == GeometryStatus::Idle && !geometry.selected ? kVolume : withAlpha(statusColor(geometry), 0.35f);
  const double d = 2 * shape.radius;
  auto sphere = [&](double z) {
    Marker ball = base(frame, Marker::SPHERE, color);
    setPose(ball, pose * tf2::Transform(tf2::Quaternion::getIdentity(), tf2::Vector3(0, 0, z)));
    ball.scale.x = ball.scale.y = ball.scale.z = d;
    out.push_back(ball);
  };
  if (!shape.capsule || shape.length <= 0) return sphere(0);
  Marker cylinder = base(frame, Marker::CYLINDER, color);  // rviz cylinders run along their z
  setPose(cylinder, pose);
  cylinder.scale.x = cylinder.scale.y = d;
  cylinder.scale.z = shape.length;
  out.push_back(cylinder);
  sphere(-shape.length / 2);
  sphere(shape.length / 2);
}

void poseMarkers(std::vector<Marker>& out, const NodeGeometry& geometry) {
  const PoseGoal& goal = *geometry.pose;
  const tf2::Transform pose = toTransform(goal.x, goal.y, goal.z, goal.roll_deg, goal.pitch_deg, goal.yaw_deg);
  const double scale = geometry.selected ? 1.5 : 1.0;
  triad(out, goal.frame, pose, 0.1 * scale, 0.008 * scale, 1.0f);
  if (geometry.shape) {
    volume(out, goal.frame, pose, geometry);
  } else if (geometry.stance) {
    // Where the walk ends: both soles, squared, around the stance.
    for (double side : {1.0, -1.0}) {
      const tf2::Transform sole =
          pose * tf2::Transform(tf2::Quaternion::getIdentity(), tf2::Vector3(0, 0.1 * side, 0.01));
      out.push_back(box(goal.frame, sole, 0.22, 0.11, 0.02,
                        withAlpha(side > 0 ? kLeftFoot : kRightFoot, drawnAsGoal(geometry) ? 0.6f : 0.35f)));
    }
  } else if (drawnAsGoal(geometry)) {
    hand(out, goal.frame, pose, geometry);
  }
  out.push_back(
      text(goal.frame, pose.getOrigin() + tf2::Vector3(0, 0, 0.13), geometry.label, 0.05, statusColor(geometry)));
}

void footstepMarkers(std::vector<Marker>& out, const NodeGeometry& geometry) {
  const float alpha = drawnAsGoal(geometry) ? 0.95f : 0.55f;
  const Color number = statusColor(geometry);
  for (std::size_t i = 0; i < geometry.footsteps.size(); ++i) {
    const FootstepGoal& step = geometry.footsteps[i];
    const tf2::Transform sole = toTransform(step.x, step.y, step.z + 0.01, 0, 0, step.yaw_deg);
    out.push_back(
        box(geometry.footstep_frame, sole, 0.22, 0.11, 0.02, withAlpha(step.left ? kLeftFoot : kRightFoot, alpha)));
    out.push_back(text(geometry.footstep_frame, sole.getOrigin() + tf2::Vector3(0, 0, 0.06), std::to_string(i + 1),
                       0.07, number));
  }
  if (!geometry.pose && !geometry.footsteps.empty()) {
    const FootstepGoal& first = geometry.footsteps.front();
    out.push_back(
        text(geometry.footstep_frame, tf2::Vector3(first.x, first.y, first.z + 0.16), geometry.label, 0.05, number));
  }
}

void screwMarkers(std::vector<Marker>& out, const NodeGeometry& geometry) {
  const ScrewGoal& screw = *geometry.screw;
  const auto& a = screw.axis_pose;
  const tf2::Transform axis = toTransform(a[0], a[1], a[2], a[3], a[4], a[5]);
  const tf2::Vector3 origin = axis.getOrigin();
  const tf2::Vector3 along = axis.getBasis().getColumn(0);
  const double length = std::max(0.3, std::abs(screw.translation) + 0.15);
  const Color status = statusColor(geometry);
  out.push_back(arrow(screw.frame, origin, origin + along * length, geometry.selected ? 0.02 : 0.013,
                      geometry.status == GeometryStatus::Idle && !geometry.selected ? kScrewAxis : status));
  // The helix a point at the nominal radius sweeps from the axis' start: rotationDeg about x while
  // advancing translation along it.
  Marker helix = base(screw.frame, Marker::LINE_STRIP, drawnAsGoal(geometry) ? status : kHelix);
  helix.scale.x = geometry.selected ? 0.012 : 0.007;
  for (int i = 0; i <= kHelixSegments; ++i) {
    const double s = static_cast<double>(i) / kHelixSegments;
    const double angle = s * screw.rotation_deg * kDegrees;
    const tf2::Vector3 local(s * screw.translation, kHelixRadius * std::cos(angle), kHelixRadius * std::sin(angle));
    helix.points.push_back(point(axis * local));
  }
  out.push_back(std::move(helix));
  if (!geometry.pose) out.push_back(text(screw.frame, origin + tf2::Vector3(0, 0, 0.1), geometry.label, 0.05, status));
}

// Where a node's dependency arrows attach: its pose goal, else its screw axis, else its last step.
bool anchor(const NodeGeometry& geometry, std::string& frame, tf2::Vector3& at) {
  if (geometry.pose) {
    frame = geometry.pose->frame;
    at = tf2::Vector3(geometry.pose->x, geometry.pose->y, geometry.pose->z);
  } else if (geometry.screw) {
    frame = geometry.screw->frame;
    at = tf2::Vector3(geometry.screw->axis_pose[0], geometry.screw->axis_pose[1], geometry.screw->axis_pose[2]);
  } else if (!geometry.footsteps.empty()) {
    frame = geometry.footstep_frame;
    const FootstepGoal& last = geometry.footsteps.back();
    at = tf2::Vector3(last.x, last.y, last.z + 0.02);
  } else {
    return false;
  }
  return true;
}

}  // namespace

std::string nodeNamespace(behavior_core::NodeId id) { return "node/" + std::to_string(id); }

std::vector<Marker> nodeMarkers(const NodeGeometry& geometry) {
  std::vector<Marker> out;
  if (geometry.pose) poseMarkers(out, geometry);
  if (!geometry.footsteps.empty()) footstepMarkers(out, geometry);
  if (geometry.screw) screwMarkers(out, geometry);
  const std::string ns = nodeNamespace(geometry.id);
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i].ns = ns;
    out[i].id = static_cast<int>(i);
  }
  return out;
}

visualization_msgs::MarkerArray selectedGoalMarkers(const std::optional<NodeGeometry>& selected) {
  visualization_msgs::MarkerArray array;
  Marker clear;
  clear.action = Marker::DELETEALL;
  array.markers.push_back(clear);
  if (!selected) return array;
  for (Marker& marker : nodeMarkers(*selected)) {
    marker.ns = "selected";
    array.markers.push_back(std::move(marker));
  }
  return array;
}

std::vector<Marker> frameMarkers(const std::vector<std::string>& frames) {
  std::vector<Marker> out;
  for (const auto& frame : frames) {
    triad(out, frame, tf2::Transform::getIdentity(), 0.15, 0.006, 0.8f);
    out.push_back(text(frame, tf2::Vector3(0, 0, -0.05), frame, 0.045, {0.9f, 0.9f, 0.9f, 0.9f}));
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i].ns = kFramesNamespace;
    out[i].id = static_cast<int>(i);
  }
  return out;
}

std::vector<Marker> dependencyArrows(const std::vector<NodeGeometry>& scene, const FrameLookup& lookup) {
  std::unordered_map<behavior_core::NodeId, const NodeGeometry*> by_id;
  for (const auto& geometry : scene) by_id[geometry.id] = &geometry;
  std::vector<Marker> out;
  for (const auto& geometry : scene) {
    auto found = geometry.execute_after ? by_id.find(geometry.execute_after) : by_id.end();
    if (found == by_id.end()) continue;
    std::string frame, from_frame;
    tf2::Vector3 to, from;
    if (!anchor(geometry, frame, to) || !anchor(*found->second, from_frame, from)) continue;
    if (from_frame != frame) {
      tf2::Transform frame_from_other;
      if (!lookup || !lookup(frame, from_frame, frame_from_other)) continue;
      from = frame_from_other * from;
    }
    // Stop short of both ends so the arrow does not hide the goals it links.
    const tf2::Vector3 span = to - from;
    const double length = span.length();
    if (length < 0.02) continue;
    const double trim = std::min(0.05, length * 0.2);
    const tf2::Vector3 direction = span / length;
    const Color color =
        geometry.execute_after_named ? Color{0.55f, 0.95f, 1.0f, 0.9f} : Color{0.85f, 0.85f, 0.85f, 0.6f};
    out.push_back(arrow(frame, from + direction * trim, to - direction * trim,
                        geometry.execute_after_named ? 0.012 : 0.007, color));
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i].ns = kExecuteAfterNamespace;
    out[i].id = static_cast<int>(i);
  }
  return out;
}

void SceneMarkers::replaceNamespace(const std::string& ns, std::vector<Marker> markers,
                                    visualization_msgs::MarkerArray& changes) {
  int& count = count_[ns];
  for (Marker& marker : markers) {
    auto shown = shown_.find({ns, marker.id});
    if (shown != shown_.end() && shown->second == marker) continue;
    changes.markers.push_back(marker);
    shown_[{ns, marker.id}] = std::move(marker);
  }
  for (int id = static_cast<int>(markers.size()); id < count; ++id) {
    Marker gone;
    gone.ns = ns;
    gone.id = id;
    gone.action = Marker::DELETE;
    changes.markers.push_back(gone);
    shown_.erase({ns, id});
  }
  count = static_cast<int>(markers.size());
  if (count == 0) count_.erase(ns);
}

visualization_msgs::MarkerArray SceneMarkers::update(const std::vector<NodeGeometry>& scene, const FrameLookup& lookup,
                                                     const std::string& fixed_frame) {
  visualization_msgs::MarkerArray changes;
  std::set<behavior_core::NodeId> present;
  std::set<std::string> frames;
  for (const auto& geometry : scene) {
    present.insert(geometry.id);
    if (geometry.pose) frames.insert(geometry.pose->frame);
    if (!geometry.footsteps.empty()) frames.insert(geometry.footstep_frame);
    if (geometry.screw) frames.insert(geometry.screw->frame);
    auto built = built_.find(geometry.id);
    if (built != built_.end() && built->second == geometry) continue;
    replaceNamespace(nodeNamespace(geometry.id), nodeMarkers(geometry), changes);
    built_[geometry.id] = geometry;
  }
  for (auto it = built_.begin(); it != built_.end();) {
    if (present.count(it->first)) {
      ++it;
      continue;
    }
    replaceNamespace(nodeNamespace(it->first), {}, changes);
    it = built_.erase(it);
  }
  frames.erase(fixed_frame);
  frames.erase("");
  replaceNamespace(kFramesNamespace, frameMarkers({frames.begin(), frames.end()}), changes);
  replaceNamespace(kExecuteAfterNamespace, dependencyArrows(scene, lookup), changes);
  return changes;
}

visualization_msgs::MarkerArray SceneMarkers::clear() {
  visualization_msgs::MarkerArray changes;
  for (const auto& entry : std::map<std::string, int>(count_)) replaceNamespace(entry.first, {}, changes);
  built_.clear();
  return changes;
}

}  // namespace rviz_behavior_panel
