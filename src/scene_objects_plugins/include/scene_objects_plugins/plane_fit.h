#pragma once
// A plane through noisy points: PCL's RANSAC (plane model, least-squares refit on the inliers),
// kept behind Eigen types so PCL's headers stay in one source file.
#include <string>
#include <vector>

#include <Eigen/Core>

namespace scene_objects_plugins {

struct PlaneFit {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();  // unit
  double offset = 0.0;                                // normal . p = offset on the plane
  std::size_t inliers = 0;
};

// Fits a plane to points with RANSAC inlier distance threshold (m). Returns "" or the reason
// (fewer than min_inliers points or inliers).
std::string fitPlane(const std::vector<Eigen::Vector3f>& points, double threshold, std::size_t min_inliers,
                     PlaneFit& fit);

}  // namespace scene_objects_plugins
