#pragma once
// From a detector's masks and the camera's organized point cloud to 3D centroids: the points under
// each mask (NaNs, where stereo had no depth, dropped) and their component-wise median, which a few
// background points at the mask's edge do not move. Malformed input (a cloud that is not organized,
// a mask of the wrong size, a box outside the image, no depth under a mask) gives a named reason,
// never a crash: these messages come from other processes. Message types only, no ros/ros.h.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <behavior_msgs/DetectionArray.h>
#include <sensor_msgs/PointCloud2.h>

namespace scene_objects_plugins {

// x, y, z of an organized cloud, row-major, NaN where there is no point.
struct OrganizedCloud {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::vector<Eigen::Vector3f> points;
  std::vector<std::uint8_t> rgb;  // r, g, b per point when the cloud has an rgb field, else empty
};

// Reads the float32 x, y, z fields of an organized cloud (height > 1), and its rgb field (PCL's
// packing: 0x00RRGGBB in 4 bytes) when there is one. Returns "" or the reason.
std::string decodeCloud(const sensor_msgs::PointCloud2& message, OrganizedCloud& cloud);

// The finite points of cloud under the detection's mask. The cloud must be the image's size
// (image_width x image_height, pixel (u, v) is point v * width + u), the box inside the image and
// the mask a mono8 image of the box's size; mask pixels > 0 select. Returns "" or the reason.
std::string maskPoints(const behavior_msgs::Detection& detection, std::uint32_t image_width, std::uint32_t image_height,
                       const OrganizedCloud& cloud, std::vector<Eigen::Vector3f>& points);

// Component-wise median of the finite points; false when there are none.
bool robustCentroid(const std::vector<Eigen::Vector3f>& points, Eigen::Vector3d& centroid);

// One detection of an image with its centroid in the cloud's frame, or why it has none.
struct CentroidDetection {
  std::string class_name;
  double confidence = 0.0;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  std::size_t points = 0;
  std::vector<Eigen::Vector3f> mask_points;  // the finite points under the mask, the cloud's frame
  std::string reason;                        // empty when centroid holds
};

// Every detection of the array against the cloud of the same image. A detection with fewer than
// min_points depth points under its mask gets a reason instead of a centroid.
std::vector<CentroidDetection> centroidDetections(const behavior_msgs::DetectionArray& detections,
                                                  const OrganizedCloud& cloud, std::size_t min_points);

}  // namespace scene_objects_plugins
