#include "scene_objects_plugins/mask_points.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <sensor_msgs/PointField.h>

namespace scene_objects_plugins {

namespace {

std::string size(std::uint64_t width, std::uint64_t height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

// The byte offset of a float32 field; false when the cloud has no such field.
bool floatField(const sensor_msgs::PointCloud2& message, const char* name, std::uint32_t& offset) {
  for (const auto& field : message.fields) {
    if (field.name != name) continue;
    if (field.datatype != sensor_msgs::PointField::FLOAT32 || field.count < 1) return false;
    offset = field.offset;
    return true;
  }
  return false;
}

}  // namespace

std::string decodeCloud(const sensor_msgs::PointCloud2& message, OrganizedCloud& cloud) {
  if (message.height <= 1) return "the cloud is not organized (height " + std::to_string(message.height) + ")";
  if (message.is_bigendian) return "big-endian clouds are not supported";
  std::uint32_t offsets[3];
  const char* names[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    if (!floatField(message, names[i], offsets[i]))
      return std::string("the cloud has no float32 field '") + names[i] + "'";
    if (std::uint64_t(offsets[i]) + sizeof(float) > message.point_step) return "the cloud's point_step is too small";
  }
  const std::uint64_t width = message.width, height = message.height;
  if (std::uint64_t(message.point_step) * width > message.row_step) return "the cloud's row_step is too small";
  if (std::uint64_t(message.row_step) * height > message.data.size()) {
    return "the cloud holds " + std::to_string(message.data.size()) + " bytes, " + size(width, height) +
           " points need " + std::to_string(std::uint64_t(message.row_step) * height);
  }
  cloud.width = message.width;
  cloud.height = message.height;
  cloud.points.resize(width * height);
  for (std::uint64_t v = 0; v < height; ++v) {
    const std::uint8_t* row = message.data.data() + v * message.row_step;
    for (std::uint64_t u = 0; u < width; ++u) {
      const std::uint8_t* point = row + u * message.point_step;
      Eigen::Vector3f& out = cloud.points[v * width + u];
      for (int i = 0; i < 3; ++i) std::memcpy(&out[i], point + offsets[i], sizeof(float));
    }
  }
  cloud.rgb.clear();
  for (const auto& field : message.fields) {
    if (field.name != "rgb" || field.count < 1 || std::uint64_t(field.offset) + 4 > message.point_step) continue;
    if (field.datatype != sensor_msgs::PointField::FLOAT32 && field.datatype != sensor_msgs::PointField::UINT32)
      continue;
    cloud.rgb.resize(3 * width * height);
    for (std::uint64_t v = 0; v < height; ++v) {
      const std::uint8_t* row = message.data.data() + v * message.row_step;
      for (std::uint64_t u = 0; u < width; ++u) {
        std::uint32_t packed;
        std::memcpy(&packed, row + u * message.point_step + field.offset, 4);
        std::uint8_t* out = &cloud.rgb[3 * (v * width + u)];
        out[0] = (packed >> 16) & 0xff, out[1] = (packed >> 8) & 0xff, out[2] = packed & 0xff;
      }
    }
    break;
  }
  return "";
}

std::string maskPoints(const behavior_msgs::Detection& detection, std::uint32_t image_width, std::uint32_t image_height,
                       const OrganizedCloud& cloud, std::vector<Eigen::Vector3f>& points) {
  points.clear();
  if (cloud.width != image_width || cloud.height != image_height) {
    return "the cloud is " + size(cloud.width, cloud.height) + ", the image " + size(image_width, image_height);
  }
  if (cloud.points.size() != std::uint64_t(cloud.width) * cloud.height) return "the cloud's points do not fill it";
  const auto& box = detection.box;
  if (box.width == 0 || box.height == 0) return "the box is empty";
  if (std::uint64_t(box.x_offset) + box.width > image_width ||
      std::uint64_t(box.y_offset) + box.height > image_height) {
    return "the box " + size(box.width, box.height) + " at (" + std::to_string(box.x_offset) + ", " +
           std::to_string(box.y_offset) + ") leaves the " + size(image_width, image_height) + " image";
  }
  const auto& mask = detection.mask;
  if (mask.width != box.width || mask.height != box.height) {
    return "the mask is " + size(mask.width, mask.height) + ", its box " + size(box.width, box.height);
  }
  if (mask.encoding != "mono8") return "the mask's encoding is '" + mask.encoding + "', not mono8";
  if (mask.step < mask.width || std::uint64_t(mask.step) * mask.height > mask.data.size()) {
    return "the mask's data does not fill its " + size(mask.width, mask.height) + " pixels";
  }
  for (std::uint32_t y = 0; y < mask.height; ++y) {
    const std::uint8_t* row = mask.data.data() + std::uint64_t(y) * mask.step;
    const std::uint64_t cloud_row = std::uint64_t(box.y_offset + y) * cloud.width + box.x_offset;
    for (std::uint32_t x = 0; x < mask.width; ++x) {
      if (row[x] == 0) continue;
      const Eigen::Vector3f& point = cloud.points[cloud_row + x];
      if (point.allFinite()) points.push_back(point);
    }
  }
  return "";
}

bool robustCentroid(const std::vector<Eigen::Vector3f>& points, Eigen::Vector3d& centroid) {
  std::vector<float> values;
  values.reserve(points.size());
  for (int axis = 0; axis < 3; ++axis) {
    values.clear();
    for (const auto& point : points) {
      if (point.allFinite()) values.push_back(point[axis]);
    }
    if (values.empty()) return false;
    auto middle = values.begin() + values.size() / 2;
    std::nth_element(values.begin(), middle, values.end());
    double median = *middle;
    if (values.size() % 2 == 0) median = 0.5 * (median + *std::max_element(values.begin(), middle));
    centroid[axis] = median;
  }
  return true;
}

std::vector<CentroidDetection> centroidDetections(const behavior_msgs::DetectionArray& detections,
                                                  const OrganizedCloud& cloud, std::size_t min_points) {
  std::vector<CentroidDetection> result;
  std::vector<Eigen::Vector3f> points;
  for (const auto& detection : detections.detections) {
    CentroidDetection out;
    out.class_name = detection.class_name;
    out.confidence = detection.confidence;
    out.reason = maskPoints(detection, detections.image_width, detections.image_height, cloud, points);
    out.points = points.size();
    if (out.reason.empty() && points.size() < std::max<std::size_t>(min_points, 1)) {
      out.reason = "only " + std::to_string(points.size()) + " depth points under the mask (at least " +
                   std::to_string(std::max<std::size_t>(min_points, 1)) + " needed)";
    }
    if (out.reason.empty() && !robustCentroid(points, out.centroid)) out.reason = "no depth under the mask";
    if (!out.reason.empty())
      out.reason = detection.class_name + ": " + out.reason;
    else
      out.mask_points = points;
    result.push_back(std::move(out));
  }
  return result;
}

}  // namespace scene_objects_plugins
