#include "scene_objects_plugins/door_object.h"

#include <algorithm>
#include <cmath>

#include "scene_objects_plugins/detected_object.h"
#include "scene_objects_plugins/plane_fit.h"
#include "scene_objects_plugins/robust_statistics.h"

namespace scene_objects_plugins {

using behavior_core::Unit;

namespace {
// A lever: a handle standing out from the face on its spindle, and the rose (the round plate on
// the face behind it, centered on the spindle) reaching above it. Points this far out are the
// handle's; the rose's top cap is what lies above the handle's top, nearer the face.
constexpr double kHandleOut = 0.035;        // m from the face
constexpr double kRoseOut = 0.03;           // m from the face, at most
constexpr double kCapAboveHandle = 0.005;   // m above the handle's top
constexpr double kExtentPercentile = 0.05;  // robust extremes of the handle's heights
constexpr std::size_t kEnoughPoints = 5;
constexpr double kFarEdgePercentile = 0.99;  // of the panel's points along the hinge direction
// The hinge fit: a frame kept (and a refit) per 2 deg the panel turns, a subsample of its points,
// at most 16 frames of the widest spread of angles. The fit's cost grows with points: 24 x 150 took 20 ms on one
// core (a door opening at 15 deg/s would cost a third of a core), 16 x 100 takes the figure in
// docs/benchmarks.md (door_hinge_fit_ms).
constexpr double kSwingStep = 2.0 * M_PI / 180.0;
constexpr std::size_t kSwingPoints = 100;
constexpr std::size_t kSwingFrames = 16;

}  // namespace

DoorObject::DoorObject() {
  fields()
      .declare("mechanismClass", &mechanismClass)
      .optional()
      .describe("The detector's class of the handle: door_lever, door_knob or push_bar.");
  fields().declare("panelClass", &panelClass).optional().describe("The detector's class of the door panel.");
  fields().declare("rule", &rule).oneOf(detectionRules()).optional().describe("Which stable mechanism detection.");
  fields()
      .declare("mechanismPoint", &mechanismPoint)
      .oneOf({"rose", "centroid"})
      .optional()
      .describe("rose: a lever's spindle, the center of the rose behind its handle; centroid: the points' median.");
  fields()
      .declare("planeThreshold", &planeThreshold, Unit::Meters)
      .range(0.002, 0.5)
      .optional()
      .describe("RANSAC inlier distance of the panel plane.");
  fields().declare("minPanelPoints", &minPanelPoints).range(3, 10000000).optional().describe("Panel points needed.");
  fields()
      .declare("trackHinge", &trackHinge)
      .optional()
      .describe(
          "While live, fit the hinge axis and open angle over the frames as the panel turns (parts "
          "hinge_axis and leaf).");
}

void DoorObject::trackPanel(const MaskPointsInWorld& panel, double normal_yaw, double stamp,
                            const Eigen::Vector2d& edge) {
  // Turned since the last frame kept (either side of the face: the fit takes the normal's sign from
  // the swing's continuity)? Else nothing new to fit.
  if (!swing_.empty() && std::abs(std::remainder(normal_yaw - swing_.back().normal_yaw, M_PI)) < kSwingStep) return;
  PanelObservation frame;
  frame.stamp = stamp;
  frame.normal_yaw = normal_yaw;
  const std::size_t stride = std::max<std::size_t>(1, panel->size() / kSwingPoints);
  for (std::size_t i = 0; i < panel->size(); i += stride) frame.points.push_back((*panel)[i].cast<double>());
  swing_.push_back(std::move(frame));
  if (swing_.size() > kSwingFrames) {
    // Full: leave out the frame nearest in angle to another (never the first, the reference), so the
    // frames keep the widest spread of angles the door showed: where it turns is the meeting line
    // of planes at different angles, poorly placed by many frames near one angle (a door closing).
    std::size_t crowded = 1;
    double nearest = M_PI;
    for (std::size_t i = 1; i < swing_.size(); ++i)
      for (std::size_t j = 0; j < swing_.size(); ++j) {
        const double apart = std::abs(std::remainder(swing_[i].normal_yaw - swing_[j].normal_yaw, M_PI));
        if (j != i && apart < nearest) nearest = apart, crowded = i;
      }
    swing_.erase(swing_.begin() + static_cast<std::ptrdiff_t>(crowded));
  }
  // From the last fit once there is one, else from the panel's far edge as seen now.
  const Eigen::Vector2d guess = hinge_fitted_ ? hinge_.axis_xy : edge;
  HingeFitResult fit;
  // Not yet (too little turn) or no convergence: a failed refit keeps the last good fit.
  if (!fitHinge(std::vector<PanelObservation>(swing_.begin(), swing_.end()), guess, HingeFitOptions{}, fit).empty())
    return;
  hinge_ = fit;
  hinge_fitted_ = true;
}

std::string DoorObject::setup(const SceneView& view, double now) {
  std::string error = chooseDetection(view, mechanismClass, rule, now, mechanism_id_);
  if (!error.empty()) return error;
  const PersistentDetection* mechanism = view.detections().find(mechanism_id_);
  const PersistentDetection* panel = nullptr;
  for (const auto* candidate : view.detections().stable(now, panelClass)) {
    if (panel == nullptr ||
        (candidate->position - mechanism->position).norm() < (panel->position - mechanism->position).norm())
      panel = candidate;
  }
  if (panel == nullptr) return "no stable " + panelClass + " detection";
  panel_id_ = panel->id;
  return refresh(view, now);
}

std::string DoorObject::refresh(const SceneView& view, double) {
  const PersistentDetection* mechanism = view.detections().find(mechanism_id_);
  const PersistentDetection* panel = view.detections().find(panel_id_);
  if (mechanism == nullptr)
    return "its " + mechanismClass + " detection #" + std::to_string(mechanism_id_) + " is lost";
  if (panel == nullptr) return "its " + panelClass + " detection #" + std::to_string(panel_id_) + " is lost";
  if (!panel->points || !mechanism->points) return "its detections carry no depth points";
  // The scene refreshes at its publish rate as well as per image: fit only points not fitted yet.
  if (hasFrames() && panel->points == fitted_panel_ && mechanism->points == fitted_mechanism_) return "";
  Eigen::Isometry3d camera;
  if (!view.viewpoint(camera)) return "no camera viewpoint yet";
  PlaneFit plane;
  std::string error = fitPlane(*panel->points, planeThreshold, static_cast<std::size_t>(minPanelPoints), plane);
  if (!error.empty()) return panelClass + ": " + error;
  // A door hangs vertically: the face's normal level, toward the camera.
  Eigen::Vector3d x(plane.normal.x(), plane.normal.y(), 0.0);
  if (x.norm() < 0.3) return panelClass + ": the fitted plane is not upright";
  x.normalize();
  const Eigen::Vector3d to_camera = camera.translation() - panel->position;
  if (x.dot(to_camera) < 0.0) x = -x;
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d y = z.cross(x);
  // The face along the level normal: the median of the panel points' distance.
  std::vector<double> along_x, along_y;
  for (const auto& p : *panel->points) {
    along_x.push_back(x.dot(p.cast<double>()));
    along_y.push_back(y.dot(p.cast<double>()));
  }
  const double face = median(along_x);
  const double panel_y = median(along_y);
  std::vector<double> mech_y, mech_z;
  for (const auto& p : *mechanism->points) {
    mech_y.push_back(y.dot(p.cast<double>()));
    mech_z.push_back(p.z());
  }
  const double mechanism_center_y = median(mech_y);
  // The hinge is on the panel's side of the mechanism (a mechanism sits near the latch edge).
  const double hinge_sign = panel_y >= mechanism_center_y ? 1.0 : -1.0;
  double mechanism_y = mechanism_center_y, height = median(mech_z);
  if (mechanismPoint == "rose") {
    // The spindle's height is the handle's middle: the middle of its extremes, not its median,
    // since the camera sees the top of a handle more than its underside.
    std::vector<double> handle_z;
    for (std::size_t i = 0; i < mech_z.size(); ++i)
      if (x.dot((*mechanism->points)[i].cast<double>()) - face >= kHandleOut) handle_z.push_back(mech_z[i]);
    if (handle_z.size() >= kEnoughPoints) {
      const double low = percentile(handle_z, kExtentPercentile), high = percentile(handle_z, 1.0 - kExtentPercentile);
      height = 0.5 * (low + high);
      // Along the face: the middle of the rose's top cap, which nothing in front hides.
      std::vector<double> cap_y;
      for (std::size_t i = 0; i < mech_z.size(); ++i)
        if (mech_z[i] >= high + kCapAboveHandle && x.dot((*mechanism->points)[i].cast<double>()) - face <= kRoseOut)
          cap_y.push_back(mech_y[i]);
      if (cap_y.size() >= kEnoughPoints) mechanism_y = median(cap_y);
    }
  }
  std::vector<double> toward_hinge;
  for (double v : along_y) toward_hinge.push_back(hinge_sign * v);
  const double hinge_y = hinge_sign * percentile(toward_hinge, kFarEdgePercentile);
  // y = z cross x points to the camera's right as it looks at the face: the hinge on +y is on its right.
  hinge_side_ = hinge_sign > 0.0 ? "right" : "left";
  auto on_face = [&](double along_y, double at_height) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear().col(0) = x;
    pose.linear().col(1) = y;
    pose.linear().col(2) = z;
    pose.translation() = face * x + along_y * y + at_height * z;
    return pose;
  };
  std::vector<double> panel_z;
  for (const auto& p : *panel->points) panel_z.push_back(p.z());
  std::vector<ObjectFrame> frames = {{"", on_face(mechanism_y, height)},
                                     {"hinge", on_face(hinge_y, height)},
                                     {"panel", on_face(panel_y, median(panel_z))}};
  if (trackHinge) {
    const Eigen::Vector3d edge = face * x + hinge_y * y;
    trackPanel(panel->points, std::atan2(x.y(), x.x()), panel->last_seen, edge.head<2>());
    if (hinge_fitted_) {
      auto on_axis = [&](double yaw) {
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        pose.translation() = Eigen::Vector3d(hinge_.axis_xy.x(), hinge_.axis_xy.y(), height);
        return pose;
      };
      // The leaf turns with this image's panel (the fit's frames are 2 deg apart): its points' bearings
      // about the fitted axis.
      std::vector<Eigen::Vector3d> points;
      for (const auto& p : *panel->points) points.push_back(p.cast<double>());
      double now_yaw = normalYawAboutAxis(points, hinge_, hinge_.normal_yaw.back());
      if (!std::isfinite(now_yaw)) now_yaw = hinge_.normal_yaw.back();
      frames.push_back({"hinge_axis", on_axis(hinge_.normal_yaw.front())});
      frames.push_back({"leaf", on_axis(now_yaw)});
    }
  }
  setFrames(std::move(frames), std::min(mechanism->last_seen, panel->last_seen));
  fitted_panel_ = panel->points;
  fitted_mechanism_ = mechanism->points;
  return "";
}

}  // namespace scene_objects_plugins
