#include "scene_objects_plugins/door_frame.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "scene_objects_plugins/robust_statistics.h"

namespace scene_objects_plugins {

using behavior_core::Unit;

namespace {
constexpr double kRecessHalfWidth = 0.025;                 // m across the strip over the hinge post
constexpr double kRecessBehind = 0.2, kRecessAhead = 0.3;  // m of the strip behind and in front of the face
constexpr double kMinReach = 0.2;                          // m from hinge to mechanism: a door panel
// Either side of the opening: points within kSideBand of the first plane, from kSideGap to
// kSideReach beyond the hinge and beyond the latch edge.
constexpr double kSideBand = 0.25, kSideGap = 0.02, kSideReach = 0.5;  // m

// The median of each coordinate; points must not be empty.
Eigen::Vector2d medianPoint(const std::vector<Eigen::Vector2d>& points) {
  std::vector<double> xs, ys;
  for (const auto& p : points) xs.push_back(p.x()), ys.push_back(p.y());
  return {median(std::move(xs)), median(std::move(ys))};
}

double angleDeg(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return std::acos(std::clamp(a.dot(b), -1.0, 1.0)) * 180.0 / M_PI;
}

std::string printed(const char* pattern, double a, double b = 0.0, double c = 0.0) {
  char text[240];
  std::snprintf(text, sizeof(text), pattern, a, b, c);
  return text;
}

// A level frame at `origin` whose x is `forward` (horizontal), z up.
Eigen::Isometry3d levelFrame(const Eigen::Vector2d& origin, double height, const Eigen::Vector2d& forward) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(std::atan2(forward.y(), forward.x()), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(origin.x(), origin.y(), height);
  return pose;
}
}  // namespace

DoorFrameObject::DoorFrameObject() {
  fields().declare("door", &door).describe("The Door object this frame extends (its mechanism and hinge).");
  fields()
      .declare("mechanismInset", &mechanismInset, Unit::Meters)
      .range(0.0, 0.5)
      .optional()
      .describe("From the mechanism to the panel's latch edge.");
  fields()
      .declare("postOffset", &postOffset, Unit::Meters)
      .range(0.0, 0.5)
      .optional()
      .describe("Beyond the latch edge: the circle the post capsule sweeps on.");
  fields().declare("capsuleRadius", &capsuleRadius, Unit::Meters).range(0.01, 0.5).optional().describe("Post capsule.");
  fields()
      .declare("capsuleBelow", &capsuleBelow, Unit::Meters)
      .range(0.0, 3.0)
      .optional()
      .describe("The capsules reach this far under the mechanism's height.");
  fields()
      .declare("capsuleAbove", &capsuleAbove, Unit::Meters)
      .range(0.0, 3.0)
      .optional()
      .describe("The capsules reach this far over the mechanism's height.");
  fields().declare("sweepStepDeg", &sweepStepDeg, Unit::Degrees).range(0.5, 45.0).optional().describe("Sweep step.");
  fields()
      .declare("maxSweepDeg", &maxSweepDeg, Unit::Degrees)
      .range(0.0, 180.0)
      .optional()
      .describe("The sweep goes this far either way from the panel.");
  fields().declare("minPostPoints", &minPostPoints).range(1, 10000000).optional().describe("Points that make a post.");
  fields()
      .declare("openThresholdDeg", &openThresholdDeg, Unit::Degrees)
      .range(0.0, 90.0)
      .optional()
      .describe("Open at least this much: push or pull from the swing's side; less: from the recess.");
  fields()
      .declare("recessPostOffset", &recessPostOffset, Unit::Meters)
      .range(0.0, 0.5)
      .optional()
      .describe("Beyond the hinge along the door's plane: the strip over the hinge post the recess check reads.");
  fields()
      .declare("recessDepth", &recessDepth, Unit::Meters)
      .range(0.005, 0.5)
      .optional()
      .describe("The hinge post's points this far in front of the face (median) mean the panel is inset: push.");
  fields().declare("minRecessPoints", &minRecessPoints).range(1, 10000000).optional().describe("Points over the post.");
}

std::string DoorFrameObject::setup(const SceneView& view, double now) {
  if (door.empty()) return "door: name the Door object this frame extends";
  return refresh(view, now);
}

std::string DoorFrameObject::refresh(const SceneView& view, double now) {
  Eigen::Isometry3d mechanism, hinge;
  double mechanism_stamp = 0.0, hinge_stamp = 0.0;
  std::string error = view.lookupFrame(door, now, mechanism, mechanism_stamp);
  if (!error.empty()) return "door '" + door + "': " + error;
  // The hinge axis once the Door fitted it over the swing, else its face's far edge.
  if (!view.lookupFrame(door + "/hinge_axis", now, hinge, hinge_stamp).empty()) {
    error = view.lookupFrame(door + "/hinge", now, hinge, hinge_stamp);
    if (!error.empty()) return "door '" + door + "': " + error;
  }
  const auto cloud = view.cloud();
  if (!cloud) return "no point cloud yet";
  if (hasFrames() && cloud->stamp == stamp()) return "";  // this cloud is already in the frames

  const Eigen::Vector2d h = hinge.translation().head<2>(), m = mechanism.translation().head<2>();
  const double height = mechanism.translation().z();
  Eigen::Vector2d to_latch = m - h;
  const double reach = to_latch.norm();
  if (reach < kMinReach) return "door '" + door + printed("': its hinge is only %.2f m from its mechanism", reach);
  to_latch /= reach;
  const double latch_edge = reach + mechanismInset, circle = latch_edge + postOffset;
  const double low = height - capsuleBelow, high = height + capsuleAbove;

  // The latch-side post: the points on the capsules' circle first, then a capsule per bearing.
  std::vector<Eigen::Vector2d> band_all, band;  // in the capsules' heights; and on their circle
  for (const auto& p : cloud->points) {
    if (p.z() < low || p.z() > high) continue;
    const Eigen::Vector2d xy = p.head<2>().cast<double>();
    band_all.push_back(xy);
    if (std::abs((xy - h).norm() - circle) <= capsuleRadius) band.push_back(xy);
  }
  const double panel_bearing = std::atan2(to_latch.y(), to_latch.x());
  const int steps = static_cast<int>(std::floor(maxSweepDeg / sweepStepDeg + 1e-9));
  std::size_t most = 0;
  bool found = false;
  Eigen::Vector2d post = Eigen::Vector2d::Zero();
  for (int k = 0; k <= 2 * steps && !found; ++k) {
    const int step = (k + 1) / 2 * (k % 2 == 1 ? 1 : -1);  // 0, +1, -1, +2, -2, ...
    const double bearing = panel_bearing + step * sweepStepDeg * M_PI / 180.0;
    const Eigen::Vector2d center = h + circle * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
    std::vector<Eigen::Vector2d> inside;
    for (const auto& p : band)
      if ((p - center).norm() <= capsuleRadius) inside.push_back(p);
    most = std::max(most, inside.size());
    if (inside.size() < static_cast<std::size_t>(minPostPoints)) continue;
    post = medianPoint(inside);
    found = true;
  }
  if (!found) {
    char text[200];
    std::snprintf(text, sizeof(text),
                  "no latch-side post within %.0f deg of the panel: the capsule held %zu points at most "
                  "(minPostPoints %d)",
                  maxSweepDeg, most, minPostPoints);
    return text;
  }
  // The door frame's plane, hinge to latch. First guess: the hinge to the post, or the closed
  // panel's own plane. Then through the medians of what the camera sees either side of the opening
  // (the posts' and the wall's near faces, at one depth): the post's visible faces bias the first,
  // and a push door's hinge lies at the far face, behind the near faces.
  const Eigen::Vector2d level_x = mechanism.linear().col(0).head<2>();
  if (level_x.norm() < 0.3) return "door '" + door + "': its frame's x is not level (is it a Door?)";
  const Eigen::Vector2d face_normal = level_x.normalized();  // toward the camera
  Eigen::Vector2d panel_plane(face_normal.y(), -face_normal.x());
  if (panel_plane.dot(to_latch) < 0.0) panel_plane = -panel_plane;
  if ((post - h).norm() < kMinReach)
    return printed("the latch-side post lies only %.2f m from the hinge", (post - h).norm());
  Eigen::Vector2d along = (post - h).normalized();
  if (angleDeg(to_latch, along) < openThresholdDeg) along = panel_plane;
  Eigen::Vector2d on_plane = h;
  {
    const Eigen::Vector2d across(-along.y(), along.x());
    std::vector<Eigen::Vector2d> hinge_points, latch_points;
    for (const auto& p : band_all) {
      const double t = (p - h).dot(along);
      if (std::abs((p - h).dot(across)) > kSideBand) continue;
      if (t < -kSideGap && t > -kSideReach) hinge_points.push_back(p);
      if (t > latch_edge + kSideGap && t < latch_edge + kSideReach) latch_points.push_back(p);
    }
    const auto enough = static_cast<std::size_t>(minRecessPoints);
    if (hinge_points.size() >= enough && latch_points.size() >= enough) {
      const Eigen::Vector2d hinge_side = medianPoint(hinge_points);
      const Eigen::Vector2d latch_side = medianPoint(latch_points);
      // The two sides lie at least the panel's width apart, unless stray points fooled the medians.
      if ((latch_side - hinge_side).norm() >= latch_edge) {
        on_plane = hinge_side;
        along = (latch_side - hinge_side).normalized();
      }
    }
  }
  const Eigen::Vector2d eye = cloud->viewpoint.head<2>();
  Eigen::Vector2d toward_camera(-along.y(), along.x());
  if (toward_camera.dot(eye - h) < 0.0) toward_camera = -toward_camera;
  const double open_deg = angleDeg(to_latch, along);
  bool push = false;
  if (open_deg >= openThresholdDeg) {
    push = to_latch.dot(toward_camera) < 0.0;  // swung away from the camera
  } else {
    // Closed: the recess. Over the hinge post, in front of the panel's face or flush with it?
    const Eigen::Vector2d over_post = h - recessPostOffset * panel_plane;
    std::vector<double> in_front;
    for (const auto& xy : band_all) {
      const double ahead = (xy - h).dot(face_normal);
      if (std::abs((xy - over_post).dot(panel_plane)) <= kRecessHalfWidth && ahead >= -kRecessBehind &&
          ahead <= kRecessAhead)
        in_front.push_back(ahead);
    }
    if (in_front.size() < static_cast<std::size_t>(minRecessPoints)) {
      char text[160];
      std::snprintf(text, sizeof(text), "recess check: %zu points over the hinge post (minRecessPoints %d)",
                    in_front.size(), minRecessPoints);
      return text;
    }
    push = median(in_front) >= recessDepth;
  }
  push_ = push;
  open_deg_ = open_deg;
  // The mechanism frame's y points to the camera's right as it looks at the face (door_object.h).
  hinge_side_ = (h - m).dot(mechanism.linear().col(1).head<2>()) > 0.0 ? "right" : "left";
  const Eigen::Vector2d through = -toward_camera;
  // The doorway's middle: half the panel's width from the hinge, on the plane.
  const Eigen::Vector2d middle = h + 0.5 * latch_edge * along;
  const Eigen::Vector2d on_line = on_plane + (middle - on_plane).dot(along) * along;
  setFrames({{"", levelFrame(on_line, height, through)},
             {"hinge", levelFrame(h, height, through)},
             {"latch_post", levelFrame(post, height, through)}},
            std::min({cloud->stamp, mechanism_stamp, hinge_stamp}));
  return "";
}

std::string DoorFrameObject::property(const std::string& key) const {
  if (!hasFrames()) return "";
  if (key == "kind") return push_ ? "push" : "pull";
  if (key == "hinge_side") return hinge_side_;
  if (key == "open_deg") return printed("%.1f", open_deg_);
  if (key == "open") return open_deg_ >= openThresholdDeg ? "true" : "false";
  return "";
}

std::string DoorFrameObject::summary() const {
  if (!hasFrames()) return "";
  return std::string(push_ ? "push" : "pull") + " door, hinge on the " + hinge_side_ +
         printed(open_deg_ >= openThresholdDeg ? ", open %.0f deg" : ", closed (%.0f deg)", open_deg_);
}

}  // namespace scene_objects_plugins
