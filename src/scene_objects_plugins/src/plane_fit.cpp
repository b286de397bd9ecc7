#include "scene_objects_plugins/plane_fit.h"

#include <pcl/ModelCoefficients.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

namespace scene_objects_plugins {

std::string fitPlane(const std::vector<Eigen::Vector3f>& points, double threshold, std::size_t min_inliers,
                     PlaneFit& fit) {
  if (points.size() < std::max<std::size_t>(min_inliers, 3)) {
    return "only " + std::to_string(points.size()) + " points for a plane (at least " + std::to_string(min_inliers) +
           ")";
  }
  auto cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  cloud->reserve(points.size());
  for (const auto& p : points) cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  pcl::SACSegmentation<pcl::PointXYZ> segmentation;
  segmentation.setModelType(pcl::SACMODEL_PLANE);
  segmentation.setMethodType(pcl::SAC_RANSAC);
  segmentation.setDistanceThreshold(threshold);
  segmentation.setMaxIterations(200);
  segmentation.setOptimizeCoefficients(true);
  segmentation.setInputCloud(cloud);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coefficients;
  segmentation.segment(inliers, coefficients);
  if (coefficients.values.size() != 4 || inliers.indices.size() < min_inliers) {
    return "no plane: " + std::to_string(inliers.indices.size()) + " of " + std::to_string(points.size()) +
           " points within " + std::to_string(threshold) + " m (at least " + std::to_string(min_inliers) + ")";
  }
  const Eigen::Vector3d n(coefficients.values[0], coefficients.values[1], coefficients.values[2]);
  if (!n.allFinite() || n.norm() < 1e-9) return "no plane: a degenerate normal";
  fit.normal = n.normalized();
  fit.offset = -coefficients.values[3] / n.norm();
  fit.inliers = inliers.indices.size();
  return "";
}

}  // namespace scene_objects_plugins
