// The head camera's ROS face, under /head_camera/: color and depth images with camera info, an
// organized xyz+rgb point cloud, and detections (published after a configurable latency, stamped
// with their image's time, as a real detector would). Renders at ~camera/rate in simulated time.
#pragma once

#include "bullet_sim/camera_model.h"
#include "bullet_sim/depth_noise.h"
#include "bullet_sim/detector.h"
#include "bullet_sim/physics_world.h"
#include "bullet_sim/rasterizer.h"

#include <behavior_msgs/DetectionArray.h>
#include <ros/ros.h>

#include <deque>
#include <memory>

namespace bullet_sim
{
class CameraPublisher
{
public:
  CameraPublisher(ros::NodeHandle& nh, ros::NodeHandle& pnh, const std::string& robot_file);
  // Renders and publishes when a frame is due at `stamp`; publishes detections whose latency passed.
  void update(const PhysicsWorld& world, const ros::Time& stamp);

private:
  void publishFrame(const ros::Time& stamp);

  CameraConfig config_;
  DetectorConfig detector_config_;
  bool enabled_ = true;
  double period_ = 0.1, latency_ = 0.08;
  ros::Time next_frame_;
  std::unique_ptr<Rasterizer> rasterizer_;
  std::unique_ptr<StereoDepthNoise> noise_;
  SeededRandom random_;
  RenderedImage image_;
  std::vector<RenderItem> items_;
  ros::Publisher color_pub_, color_info_pub_, depth_pub_, depth_info_pub_, points_pub_, detections_pub_;
  std::deque<std::pair<ros::Time, behavior_msgs::DetectionArray>> pending_detections_;
};
}  // namespace bullet_sim
