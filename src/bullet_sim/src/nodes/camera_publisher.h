// The head camera's ROS face, under /head_camera/: color and depth images with camera info, an
// organized xyz+rgb point cloud, and detections (published after a configurable latency, stamped
// with their image's time, as a real detector would). Renders at ~camera/rate in simulated time.
// /head_camera/capture_full_resolution (std_srvs/Trigger) adds one full-resolution frame
// (1280x720 by default) at the next tick, on /head_camera/full_res/...
// /head_camera/set_streaming (std_srvs/SetBool) stops and restarts every output, as a camera that
// stops streaming would (fault injection: the scene's objects go stale).
#pragma once

#include "bullet_sim/camera_model.h"
#include "bullet_sim/depth_noise.h"
#include "bullet_sim/detector.h"
#include "bullet_sim/physics_world.h"
#include "bullet_sim/rasterizer.h"

#include <behavior_msgs/DetectionArray.h>
#include <ros/ros.h>
#include <std_srvs/SetBool.h>
#include <std_srvs/Trigger.h>

#include <deque>
#include <memory>

namespace bullet_sim {
class CameraPublisher {
 public:
  CameraPublisher(ros::NodeHandle& nh, ros::NodeHandle& pnh, const std::string& robot_file);
  // Renders and publishes when a frame is due at `stamp`; publishes detections whose latency passed.
  void update(const PhysicsWorld& world, const ros::Time& stamp);

 private:
  struct ImageOutputs {
    ros::Publisher color, color_info, depth, depth_info, points;
    void advertise(ros::NodeHandle& nh);
  };
  // Publishes the noisy image; `always` ignores subscriber counts (one-shot full-resolution frames).
  void publishImages(const RenderedImage& image, const PinholeModel& model, ImageOutputs& out, const ros::Time& stamp,
                     bool always);
  bool requestFullResolution(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);
  bool setStreaming(std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res);

  CameraConfig config_;
  DetectorConfig detector_config_;
  bool enabled_ = true;
  bool streaming_ = true;  // set_streaming false: nothing is rendered or published
  double period_ = 0.1, latency_ = 0.08;
  ros::Time next_frame_;
  std::unique_ptr<Rasterizer> rasterizer_, full_rasterizer_;
  std::unique_ptr<StereoDepthNoise> noise_;
  SeededRandom random_;
  RenderedImage image_, full_image_;
  std::vector<RenderItem> items_;
  ImageOutputs outputs_, full_outputs_;
  ros::Publisher detections_pub_;
  ros::ServiceServer full_res_service_, streaming_service_;
  bool full_res_requested_ = false;
  std::deque<std::pair<ros::Time, behavior_msgs::DetectionArray>> pending_detections_;
};
}  // namespace bullet_sim
