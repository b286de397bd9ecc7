#pragma once
// A real color detector beside the simulator's semantic stand-in: colored balls found by HSV
// segmentation (one threshold range per color, hue wrapping through 0 for red), cleaned by a
// morphological opening, their outer contours kept when round and large enough. Round is judged
// on pixels, where a small disc's staircase outline makes circularity (4 pi A / P^2) rate a square
// above a disc: a disc fills most of its enclosing circle (a rectangle does not), about pi/4 of its
// bounding box (a square or an upright rectangle fills all of it, a turned square half) and its box
// is about square (a half-hidden ball's is not). Each ball becomes a detection of class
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
  double min_circle_fill = 0.65;  // area / enclosing circle's: a pixelated disc 0.66 (r 2 px) to 0.93
  double min_box_fill = 0.6;      // area / bounding box's: a disc about 0.72-0.8, a turned square 0.5
  double max_box_fill = 0.88;     // an upright square or rectangle: 1
  double max_aspect = 1.4;        // of the bounding box, long side over short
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
  double confidence = 0.0;  // the roundness: its enclosing circle's fill, at most 1
  double area_px = 0.0;
};

// Every round blob of a configured color in a 3-channel 8-bit image (bgr: true for OpenCV's BGR
// order, false for RGB, as sensor_msgs' rgb8). Throws std::invalid_argument on an image that is not
// CV_8UC3; an empty image has no balls.
std::vector<ColorBall> detectColorBalls(const cv::Mat& image, bool bgr, const HsvBallDetectorConfig& config);

}  // namespace scene_objects_plugins
