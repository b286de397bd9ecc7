#pragma once
// The operator's first-person view of the scene (paper, "Behavior scene" figure): the camera's
// color image with each detection's mask tinted by its class, the persistent detections marked
// stable (filled) or unstable (ring) with their ids, and the scene objects' frames drawn as axes
// with their names, and the goal of the action the operator selected (the panel's markers of it:
// hand pose, footsteps, shape volume, screw axis) as outlines, all projected with the camera's
// pinhole model. OpenCV only, no ROS.

#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "scene_objects_plugins/shape_count.h"

namespace scene_objects_plugins {

struct OverlayDetection {
  std::string class_name;
  double confidence = 0.0;
  cv::Rect box;  // pixels in the image
  cv::Mat mask;  // CV_8UC1, box-sized, nonzero on the instance; empty: the box alone is drawn
};

struct OverlayTrack {                                            // a persistent detection
  std::string label;                                             // "#3 door_lever"
  Eigen::Vector3d position_in_camera = Eigen::Vector3d::Zero();  // optical frame
  bool stable = false;
};

struct OverlayFrame {  // a scene object's frame
  std::string name;
  Eigen::Isometry3d pose_in_camera = Eigen::Isometry3d::Identity();  // optical frame
  bool frozen = false;
  bool ready = true;
};

// One piece of the selected action's goal, as an rviz marker describes it.
struct OverlayGoalPart {
  enum class Kind { Arrow, Box, Sphere, Cylinder, LineStrip, Text };
  Kind kind = Kind::Box;
  Eigen::Isometry3d pose_in_camera = Eigen::Isometry3d::Identity();  // optical frame
  Eigen::Vector3d scale = Eigen::Vector3d::Constant(0.1);            // rviz's: full extents (box, sphere, cylinder)
  std::vector<Eigen::Vector3d> points;           // arrow (from, to) and line strip, in the pose's frame
  cv::Scalar color = cv::Scalar(255, 255, 255);  // BGR
  std::string text;                              // Text: drawn at the pose's origin
};

struct OverlayContent {
  PinholeIntrinsics camera;  // of the image drawn on (scaled already if the image was)
  std::vector<OverlayDetection> detections;
  std::vector<OverlayTrack> tracks;
  std::vector<OverlayFrame> frames;
  std::vector<OverlayGoalPart> goal;  // the selected action's; drawn over everything else
  double axis_length = 0.1;           // m, the drawn frame axes
  double tint = 0.45;                 // share of the class color in a mask's pixels
};

// A class's color (BGR), the same on every call and in every process: hashed from the name.
cv::Scalar classColor(const std::string& class_name);

// Pixel of a point in the optical frame; false behind the camera or without intrinsics.
bool projectToPixel(const PinholeIntrinsics& camera, const Eigen::Vector3d& point, cv::Point2d& pixel);

// Draws the content on image (CV_8UC3, BGR).
void drawSceneOverlay(const OverlayContent& content, cv::Mat& image);

}  // namespace scene_objects_plugins
