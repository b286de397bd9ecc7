#pragma once
// The door's hinge axis and its open angle from the panel seen while it swings (paper, "Door Panel
// Object": the hinge axis and open angle refined over frames while the door moves): every frame's
// panel face is a plane through a vertical line a fixed distance from the axis, turned by that
// frame's angle. A least-squares fit (Ceres, a Cauchy loss so the handle, the hand on it and the
// door frame's edge weigh little) of the axis' position, the face's offset from it and one angle
// per frame to the panel points of all frames. Needs the panel at several angles: a closed door
// does not tell where it turns. No ROS; Ceres stays inside hinge_fit.cpp.

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace scene_objects_plugins {

struct PanelObservation {
  double stamp = 0.0;                   // s
  std::vector<Eigen::Vector3d> points;  // the panel face's points, world frame (z up)
  double normal_yaw = 0.0;              // rad: the face normal's yaw as this frame's plane fit has it
};

struct HingeFitOptions {
  double loss_scale = 0.02;           // m: the Cauchy loss' scale (stereo noise at door distance)
  double min_angle_spread_deg = 5.0;  // the frames' normals must spread at least this much
  std::size_t min_frames = 3;
  double face_offset_guess = 0.0;   // m: the face's distance from the axis, along its normal
  double face_offset_sigma = 0.03;  // m: how far the fit may take it (a prior, as one point)
  int max_iterations = 50;
};

struct HingeFitResult {
  Eigen::Vector2d axis_xy = Eigen::Vector2d::Zero();  // world x, y of the vertical hinge axis
  double face_offset = 0.0;                           // m
  std::vector<double> normal_yaw;                     // rad, per frame, refined
  double rms = 0.0;                                   // m: of the residuals under 3 loss scales
  int iterations = 0;
};

// The yaw equal to `yaw` or opposite it (a plane's normal either way) nearest to `previous`: a
// swinging face's normal kept on one side of it from frame to frame.
double continuingNormalYaw(double previous, double yaw);

// The face's normal yaw in one more frame once the axis is known: from each point's bearing about
// the axis (less the face's offset), the median, on the side that continues previous_yaw. Robust
// where a plane fit of an oblique panel is not (a point of the door frame moves a median little).
// NaN with fewer than 10 points 10 cm or more from the axis.
double normalYawAboutAxis(const std::vector<Eigen::Vector3d>& points, const HingeFitResult& fit, double previous_yaw);

// frames in time order; axis_guess: where the hinge is believed to be (the panel's far edge).
// Returns "" or why there is no fit (too few frames, too little motion, no convergence).
std::string fitHinge(const std::vector<PanelObservation>& frames, const Eigen::Vector2d& axis_guess,
                     const HingeFitOptions& options, HingeFitResult& result);

}  // namespace scene_objects_plugins
