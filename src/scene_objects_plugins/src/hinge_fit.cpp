#include "scene_objects_plugins/hinge_fit.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <ceres/ceres.h>

#include "scene_objects_plugins/robust_statistics.h"

namespace scene_objects_plugins {

namespace {
// A point's distance from its frame's face plane: the plane's normal n(yaw) is level, and the plane
// lies face_offset from the axis along n.
struct FacePlaneResidual {
  FacePlaneResidual(double x, double y) : x(x), y(y) {}
  template <typename T>
  bool operator()(const T* axis, const T* offset, const T* yaw, T* residual) const {
    residual[0] = ceres::cos(yaw[0]) * (T(x) - axis[0]) + ceres::sin(yaw[0]) * (T(y) - axis[1]) - offset[0];
    return true;
  }
  double x, y;
};

struct OffsetPrior {
  OffsetPrior(double guess, double weight) : guess(guess), weight(weight) {}
  template <typename T>
  bool operator()(const T* offset, T* residual) const {
    residual[0] = T(weight) * (offset[0] - T(guess));
    return true;
  }
  double guess, weight;
};

double wrap(double angle) { return std::remainder(angle, 2.0 * M_PI); }

}  // namespace

double continuingNormalYaw(double previous, double yaw) { return previous + std::remainder(yaw - previous, M_PI); }

double normalYawAboutAxis(const std::vector<Eigen::Vector3d>& points, const HingeFitResult& fit, double previous_yaw) {
  // A point d from the axis lies at offset along the normal n(yaw) and s along the face's
  // direction t (n turned +90 deg): its bearing is yaw + atan2(s, offset), s's sign the side of the
  // axis it is on (as the previous normal has it).
  const Eigen::Vector2d previous_t(-std::sin(previous_yaw), std::cos(previous_yaw));
  const double c = fit.face_offset;
  std::vector<double> yaws;
  for (const auto& p : points) {
    const Eigen::Vector2d d = p.head<2>() - fit.axis_xy;
    const double r = d.norm();
    if (!std::isfinite(r) || r < 0.1) continue;
    const double s = (d.dot(previous_t) >= 0.0 ? 1.0 : -1.0) * std::sqrt(r * r - c * c);
    yaws.push_back(continuingNormalYaw(previous_yaw, std::atan2(d.y(), d.x()) - std::atan2(s, c)));
  }
  if (yaws.size() < 10) return std::nan("");
  return wrap(median(std::move(yaws)));
}

std::string fitHinge(const std::vector<PanelObservation>& frames, const Eigen::Vector2d& axis_guess,
                     const HingeFitOptions& options, HingeFitResult& result) {
  if (frames.size() < options.min_frames)
    return "the panel seen in " + std::to_string(frames.size()) + " frames (at least " +
           std::to_string(options.min_frames) + ")";
  // The normals as one continuous run: each frame's within 90 deg of the one before, turned by
  // 180 deg where its plane fit took the face's other side (a door swung past the camera's line of
  // sight), and unwrapped, so a door swinging through 180 deg stays continuous.
  std::vector<double> yaw{frames.front().normal_yaw};
  for (std::size_t i = 1; i < frames.size(); ++i) yaw.push_back(continuingNormalYaw(yaw.back(), frames[i].normal_yaw));
  const auto [low, high] = std::minmax_element(yaw.begin(), yaw.end());
  const double spread_deg = (*high - *low) * 180.0 / M_PI;
  if (spread_deg < options.min_angle_spread_deg) {
    char text[160];
    std::snprintf(text, sizeof(text),
                  "the panel turned %.1f deg over %zu frames (at least %.1f): the door has not moved", spread_deg,
                  frames.size(), options.min_angle_spread_deg);
    return text;
  }
  double axis[2] = {axis_guess.x(), axis_guess.y()};
  double offset = options.face_offset_guess;
  ceres::Problem problem;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    for (const auto& p : frames[i].points) {
      if (!p.allFinite()) continue;
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<FacePlaneResidual, 1, 2, 1, 1>(new FacePlaneResidual(p.x(), p.y())),
          new ceres::CauchyLoss(options.loss_scale), axis, &offset, &yaw[i]);
    }
    if (!problem.HasParameterBlock(&yaw[i])) return "frame " + std::to_string(i) + " holds no finite panel point";
  }
  // The offset's prior: an offset face_offset_sigma off costs as much as every point lying a loss
  // scale off its plane.
  const double weight = std::sqrt(double(problem.NumResidualBlocks())) * options.loss_scale / options.face_offset_sigma;
  problem.AddResidualBlock(
      new ceres::AutoDiffCostFunction<OffsetPrior, 1, 1>(new OffsetPrior(options.face_offset_guess, weight)), nullptr,
      &offset);
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::DENSE_QR;
  solver.max_num_iterations = options.max_iterations;
  solver.logging_type = ceres::SILENT;
  // The axis and the face offset trade against each other along the mean normal, where the cost
  // is nearly flat with a small swing: stop on the parameters, not on the cost's relative change.
  solver.function_tolerance = 1e-12;
  solver.gradient_tolerance = 1e-14;
  solver.parameter_tolerance = 1e-10;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  if (!summary.IsSolutionUsable()) return "the hinge fit did not converge: " + summary.message;
  result.axis_xy = Eigen::Vector2d(axis[0], axis[1]);
  result.face_offset = offset;
  result.iterations = static_cast<int>(summary.iterations.size());
  double sum = 0.0;
  std::size_t inliers = 0;
  for (std::size_t i = 0; i < frames.size(); ++i)
    for (const auto& p : frames[i].points) {
      const double r = std::cos(yaw[i]) * (p.x() - axis[0]) + std::sin(yaw[i]) * (p.y() - axis[1]) - offset;
      if (!std::isfinite(r) || std::abs(r) > 3.0 * options.loss_scale) continue;
      sum += r * r;
      ++inliers;
    }
  result.rms = inliers ? std::sqrt(sum / double(inliers)) : 0.0;
  // With the face on the axis (offset 0) a plane's normal and its opposite fit alike: keep the run
  // continuous, as it started.
  for (std::size_t i = 1; i < yaw.size(); ++i) yaw[i] = continuingNormalYaw(yaw[i - 1], yaw[i]);
  result.normal_yaw.clear();
  for (double y : yaw) result.normal_yaw.push_back(wrap(y));
  return "";
}

}  // namespace scene_objects_plugins
