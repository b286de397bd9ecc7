// The OpenCV color-ball detector's ROS side, shared by the `hsv_ball_detector` executable and the
// scene_objects_plugins/HsvBallDetector nodelet. Subscribes `image` (rgb8 or bgr8, e.g.
// /head_camera/color/image_raw), publishes `detections` (behavior_msgs/DetectionArray, the image's
// header, class "<class_prefix>/<color>"). Parameters (private): class_prefix, min_area_px,
// max_area_px, min_circle_fill, min_box_fill, max_box_fill, max_aspect, opening_px, and colors: a
// list of {color: yellow, hue: [20, 32], saturation: [120, 255], value: [60, 255]} (OpenCV's HSV
// scale); without it the simulator's named colors.
#pragma once

#include <ros/ros.h>
#include <sensor_msgs/Image.h>

#include <memory>
#include <string>

#include "scene_objects_plugins/hsv_ball_detector.h"

namespace scene_objects_plugins {

class HsvBallDetectorNode {
 public:
  // Reads the configuration from `params`; nullptr and the reason, naming the entry, when it is bad.
  static std::unique_ptr<HsvBallDetectorNode> create(ros::NodeHandle& nh, ros::NodeHandle& params, std::string* error);

 private:
  HsvBallDetectorNode(ros::NodeHandle& nh, const HsvBallDetectorConfig& config);
  void onImage(const sensor_msgs::ImageConstPtr& image);

  HsvBallDetectorConfig config_;
  ros::Publisher publisher_;
  ros::Subscriber subscriber_;
};

}  // namespace scene_objects_plugins
