// The mask's points from the organized cloud and their robust centroid; malformed masks and clouds
// give named reasons.
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include <sensor_msgs/PointField.h>

#include "scene_objects_plugins/mask_points.h"

using namespace scene_objects_plugins;

namespace {
const float kNaN = std::nanf("");

// A width x height cloud, every point at (u, v, depth).
OrganizedCloud cloudAt(std::uint32_t width, std::uint32_t height, float depth) {
  OrganizedCloud cloud;
  cloud.width = width;
  cloud.height = height;
  for (std::uint32_t v = 0; v < height; ++v) {
    for (std::uint32_t u = 0; u < width; ++u) cloud.points.emplace_back(float(u), float(v), depth);
  }
  return cloud;
}

behavior_msgs::Detection detection(std::uint32_t x, std::uint32_t y, std::uint32_t w, std::uint32_t h,
                                   std::uint8_t fill = 255) {
  behavior_msgs::Detection d;
  d.class_name = "sports_ball";
  d.confidence = 0.9f;
  d.box.x_offset = x;
  d.box.y_offset = y;
  d.box.width = w;
  d.box.height = h;
  d.mask.width = w;
  d.mask.height = h;
  d.mask.step = w;
  d.mask.encoding = "mono8";
  d.mask.data.assign(std::size_t(w) * h, fill);
  return d;
}
}  // namespace

TEST(MaskPoints, SelectsThePointsUnderTheMask) {
  auto cloud = cloudAt(8, 6, 2.0f);
  auto d = detection(2, 1, 3, 2);
  d.mask.data[0] = 0;  // pixel (2, 1) is background
  std::vector<Eigen::Vector3f> points;
  ASSERT_EQ(maskPoints(d, 8, 6, cloud, points), "");
  ASSERT_EQ(points.size(), 5u);
  EXPECT_EQ(points[0], Eigen::Vector3f(3, 1, 2));
  EXPECT_EQ(points[4], Eigen::Vector3f(4, 2, 2));
}

TEST(MaskPoints, MedianCentroidIgnoresNaNsAndOutliers) {
  std::vector<Eigen::Vector3f> points{{1, 1, 1}, {1.1f, 1, 1}, {0.9f, 1, 1}, {50, 50, 50}, {kNaN, kNaN, kNaN}};
  Eigen::Vector3d centroid;
  ASSERT_TRUE(robustCentroid(points, centroid));
  EXPECT_NEAR(centroid.x(), 1.05, 1e-6);  // even count: mean of the middle two (1.0, 1.1)
  EXPECT_NEAR(centroid.z(), 1.0, 1e-6);
  EXPECT_FALSE(robustCentroid({{kNaN, kNaN, kNaN}}, centroid));
  EXPECT_FALSE(robustCentroid({}, centroid));
}

TEST(MaskPoints, WrongSizesGiveNamedReasons) {
  auto cloud = cloudAt(8, 6, 2.0f);
  std::vector<Eigen::Vector3f> points;
  auto d = detection(2, 1, 3, 2);
  d.mask.width = 4;
  EXPECT_EQ(maskPoints(d, 8, 6, cloud, points), "the mask is 4x2, its box 3x2");
  EXPECT_EQ(maskPoints(detection(6, 1, 3, 2), 8, 6, cloud, points), "the box 3x2 at (6, 1) leaves the 8x6 image");
  EXPECT_EQ(maskPoints(detection(0, 0, 3, 2), 16, 12, cloud, points), "the cloud is 8x6, the image 16x12");
  auto short_data = detection(0, 0, 3, 2);
  short_data.mask.data.resize(5);
  EXPECT_EQ(maskPoints(short_data, 8, 6, cloud, points), "the mask's data does not fill its 3x2 pixels");
  auto rgb = detection(0, 0, 3, 2);
  rgb.mask.encoding = "rgb8";
  EXPECT_EQ(maskPoints(rgb, 8, 6, cloud, points), "the mask's encoding is 'rgb8', not mono8");
  EXPECT_EQ(maskPoints(detection(0, 0, 0, 2), 8, 6, cloud, points), "the box is empty");
}

TEST(MaskPoints, AllNaNCloudGivesAReasonPerDetection) {
  auto cloud = cloudAt(8, 6, kNaN);
  behavior_msgs::DetectionArray array;
  array.image_width = 8;
  array.image_height = 6;
  array.detections = {detection(0, 0, 4, 4)};
  auto result = centroidDetections(array, cloud, 5);
  ASSERT_EQ(result.size(), 1u);
  EXPECT_EQ(result[0].reason, "sports_ball: only 0 depth points under the mask (at least 5 needed)");
  cloud = cloudAt(8, 6, 1.5f);
  result = centroidDetections(array, cloud, 5);
  EXPECT_EQ(result[0].reason, "");
  EXPECT_NEAR(result[0].centroid.z(), 1.5, 1e-6);
  EXPECT_EQ(result[0].points, 16u);
}

TEST(MaskPoints, DecodesAnOrganizedCloudAndRefusesOthers) {
  sensor_msgs::PointCloud2 message;
  message.width = 2;
  message.height = 2;
  message.point_step = 16;
  message.row_step = 32;
  for (const char* name : {"x", "y", "z", "rgb"}) {
    sensor_msgs::PointField field;
    field.name = name;
    field.offset = 4 * message.fields.size();
    field.datatype = sensor_msgs::PointField::FLOAT32;
    field.count = 1;
    message.fields.push_back(field);
  }
  message.data.resize(64);
  for (int i = 0; i < 4; ++i) {
    float xyz[3] = {float(i), 2.0f * i, kNaN};
    std::memcpy(&message.data[16 * i], xyz, sizeof(xyz));
  }
  OrganizedCloud cloud;
  ASSERT_EQ(decodeCloud(message, cloud), "");
  ASSERT_EQ(cloud.points.size(), 4u);
  EXPECT_EQ(cloud.points[3].y(), 6.0f);
  EXPECT_TRUE(std::isnan(cloud.points[3].z()));

  auto truncated = message;
  truncated.data.resize(60);
  EXPECT_EQ(decodeCloud(truncated, cloud), "the cloud holds 60 bytes, 2x2 points need 64");
  auto flat = message;
  flat.height = 1;
  EXPECT_EQ(decodeCloud(flat, cloud), "the cloud is not organized (height 1)");
  auto no_z = message;
  no_z.fields[2].name = "w";
  EXPECT_EQ(decodeCloud(no_z, cloud), "the cloud has no float32 field 'z'");
  auto bad_offset = message;
  bad_offset.fields[2].offset = 14;
  EXPECT_EQ(decodeCloud(bad_offset, cloud), "the cloud's point_step is too small");
}
