#include "humanoid_wbc/balance_stabilizer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace humanoid_wbc {

namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Andrew's monotone chain; returns the hull counter-clockwise without repeating the first point.
std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> points) {
  std::sort(points.begin(), points.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (points.size() < 3) return points;
  std::vector<Eigen::Vector2d> hull(2 * points.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    while (k >= 2 && cross(hull[k - 1] - hull[k - 2], points[i] - hull[k - 2]) <= 0) --k;
    hull[k++] = points[i];
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 1] - hull[k - 2], points[i] - hull[k - 2]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

Eigen::Vector2d nearestOnSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
  const Eigen::Vector2d ab = b - a;
  const double length2 = ab.squaredNorm();
  if (length2 <= 0.0) return a;
  return a + std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) * ab;
}

}  // namespace

BalanceStabilizer::BalanceStabilizer(const BalanceStabilizerParameters& parameters,
                                     const WalkingParameters& walking_parameters, double dt)
    : parameters_(parameters), dt_(dt) {
  if (!(dt > 0.0)) throw std::invalid_argument("BalanceStabilizer: dt must be positive");
  if (!(walking_parameters.com_height > 0.0) || !(walking_parameters.gravity > 0.0))
    throw std::invalid_argument("BalanceStabilizer: com_height and gravity must be positive");
  if (parameters.dcm_gain < 0.0 || parameters.offset_leak < 0.0 || parameters.max_com_offset < 0.0 ||
      parameters.max_zmp_offset < 0.0 || parameters.zmp_margin < 0.0)
    throw std::invalid_argument("BalanceStabilizer: gains, limits and margin must not be negative");
  if (!(parameters.sole_front + parameters.sole_back > 2.0 * parameters.zmp_margin) ||
      !(parameters.sole_half_width > parameters.zmp_margin))
    throw std::invalid_argument("BalanceStabilizer: the sole is smaller than twice zmp_margin");
  omega_ = std::sqrt(walking_parameters.gravity / walking_parameters.com_height);
}

void BalanceStabilizer::reset() {
  offset_.setZero();
  offset_velocity_.setZero();
  output_ = BalanceStabilizerOutput();
}

std::vector<Eigen::Vector2d> BalanceStabilizer::supportPolygon(const WalkingReference& reference) const {
  const double m = parameters_.zmp_margin;
  const double front = parameters_.sole_front - m, back = -parameters_.sole_back + m;
  const double half = parameters_.sole_half_width - m;
  std::vector<Eigen::Vector2d> corners;
  for (int side = 0; side < 2; ++side) {
    if (!reference.in_contact[side]) continue;
    const Eigen::Isometry3d& sole = reference.sole[side];
    for (double x : {back, front})
      for (double y : {-half, half}) corners.push_back((sole * Eigen::Vector3d(x, y, 0.0)).head<2>());
  }
  return convexHull(corners);
}

Eigen::Vector2d BalanceStabilizer::clampToPolygon(const std::vector<Eigen::Vector2d>& polygon,
                                                  const Eigen::Vector2d& p) {
  if (polygon.empty()) return p;
  if (polygon.size() == 1) return polygon.front();
  bool inside = polygon.size() >= 3;
  Eigen::Vector2d nearest = polygon.front();
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % polygon.size()];
    if (cross(b - a, p - a) < 0.0) inside = false;
    const Eigen::Vector2d candidate = nearestOnSegment(a, b, p);
    const double distance = (candidate - p).squaredNorm();
    if (distance < best) {
      best = distance;
      nearest = candidate;
    }
  }
  return inside ? p : nearest;
}

const BalanceStabilizerOutput& BalanceStabilizer::update(const WalkingReference& reference,
                                                         const Eigen::Vector3d& measured_com,
                                                         const Eigen::Vector3d& measured_com_velocity) {
  output_.com_position = reference.com_position;
  if (!measured_com.allFinite() || !measured_com_velocity.allFinite()) {
    // Without a usable measurement the plan is the best guess; keep the last correction.
    output_.com_position.head<2>() += offset_;
    output_.commanded_zmp = reference.zmp;
    return output_;
  }
  const Eigen::Vector2d com_error = measured_com.head<2>() - reference.com_position.head<2>();
  const Eigen::Vector2d velocity_error = measured_com_velocity.head<2>() - reference.com_velocity.head<2>();
  output_.dcm_error = com_error + velocity_error / omega_;

  // With the DCM xi = c + c_dot / omega, xi_dot = omega (xi - p): moving the ZMP by
  // (1 + k / omega) times the DCM error makes that error decay at rate k.
  Eigen::Vector2d zmp_shift = (1.0 + parameters_.dcm_gain / omega_) * output_.dcm_error;
  if (zmp_shift.norm() > parameters_.max_zmp_offset) zmp_shift *= parameters_.max_zmp_offset / zmp_shift.norm();
  const Eigen::Vector2d wanted = reference.zmp + zmp_shift;
  output_.commanded_zmp = clampToPolygon(supportPolygon(reference), wanted);
  output_.zmp_saturated = (output_.commanded_zmp - wanted).norm() > 1e-9;

  // The CoM offset whose cart-table ZMP is the commanded one: c_ddot = omega^2 (c - p), relative
  // to the plan; the leak returns the offset to zero once the DCM error is gone.
  const Eigen::Vector2d zmp_offset = output_.commanded_zmp - reference.zmp;
  const Eigen::Vector2d offset_acceleration = omega_ * omega_ * (com_error - zmp_offset);
  offset_velocity_ += offset_acceleration * dt_;
  offset_ += (offset_velocity_ - parameters_.offset_leak * offset_) * dt_;
  const double norm = offset_.norm();
  if (norm > parameters_.max_com_offset) {
    offset_ *= parameters_.max_com_offset / norm;
    const Eigen::Vector2d outward = offset_ / offset_.norm();
    const double along = offset_velocity_.dot(outward);
    if (along > 0.0) offset_velocity_ -= along * outward;
  }
  output_.com_position.head<2>() += offset_;
  return output_;
}

}  // namespace humanoid_wbc
