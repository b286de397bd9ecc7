#pragma once
// A real color detector beside the simulator's semantic stand-in: colored balls found by HSV
// segmentation (one threshold range per color, hue wrapping through 0 for red), cleaned by a
// morphological opening, their outer contours kept when round (circularity and the fill of their
// enclosing circle) and large enough. Each ball becomes a detection of class
// "<class_prefix>/<color>" with a box-sized mask, as a segmentation network reports it, so the scene
// treats it like any other detector. OpenCV only, no ROS: the node wrapper converts messages.

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace scene_objects_plugins {

// OpenCV's HSV scale: hue 0..179 (degrees / 2), saturation and value 0..255. A range with
// hue_min > hue_max wraps through 0 (red: 170..10).
struct HsvColorRange {
  std::string color;
  int hue_min = 0, hue_max = 179;
  int saturation_min = 100, saturation_max = 255;
  int value_min = 60, value_max = 255;
};

struct HsvBallDetectorConfig {
  std::vector<HsvColorRange> colors;
  std::string class_prefix = "sports_ball";
  double min_area_px = 12.0;  // a 6 cm ball 2.5 m away covers ~30 px at 320x180
  double max_area_px = 1.0e6;
  double min_circularity = 0.7;   // 4 pi area / perimeter^2: a disc ~0.9 (pixelated), a square 0.785
  double min_circle_fill = 0.65;  // area / area of the enclosing circle: a disc ~1, a square 0.64
  int opening_px = 1;             // radius of the opening that removes speckle; 0: none
};

// The colors the simulator paints (bullet_sim's named colors) with margins for its shading, which
// scales value only: yellow, blue, red, green, orange.
HsvBallDetectorConfig defaultHsvBallDetectorConfig();

// Returns "" or why the configuration cannot work (a range outside OpenCV's scale, no colors,
// an unnamed color, min above max), naming the color.
std::string validateConfig(const HsvBallDetectorConfig& config);

struct ColorBall {
  std::string class_name;  // "<class_prefix>/<color>"
  std::string color;
  cv::Rect box;             // in the image
  cv::Mat mask;             // CV_8UC1, box-sized, 255 inside the ball's contour
  double confidence = 0.0;  // the roundness: min(1, circularity) * min(1, circle fill)
  double area_px = 0.0;
};

// Every round blob of a configured color in a 3-channel 8-bit image (bgr: true for OpenCV's BGR
// order, false for RGB, as sensor_msgs' rgb8). Throws std::invalid_argument on an image that is not
// CV_8UC3; an empty image has no balls.
std::vector<ColorBall> detectColorBalls(const cv::Mat& image, bool bgr, const HsvBallDetectorConfig& config);

}  // namespace scene_objects_plugins
