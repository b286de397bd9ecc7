#include "scene_objects_plugins/hsv_ball_detector.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace scene_objects_plugins {

HsvBallDetectorConfig defaultHsvBallDetectorConfig() {
  // bullet_sim's yellow (0.95, 0.85, 0.1) is hue 53 deg (26), blue (0.1, 0.3, 0.9) 225 deg (112),
  // red (0.85, 0.1, 0.1) 0, green (0.1, 0.7, 0.2) 130 deg (65), orange (0.95, 0.5, 0.1) 28 deg (14);
  // all near saturation 0.89, and the shading keeps 0.45 of the value at least.
  HsvBallDetectorConfig config;
  config.colors = {{"yellow", 20, 32, 120, 255, 60, 255},
                   {"orange", 9, 18, 120, 255, 60, 255},
                   {"red", 172, 5, 120, 255, 60, 255},
                   {"green", 55, 75, 120, 255, 40, 255},
                   {"blue", 100, 125, 120, 255, 40, 255}};
  return config;
}

std::string validateConfig(const HsvBallDetectorConfig& config) {
  if (config.colors.empty()) return "no colors configured";
  for (std::size_t i = 0; i < config.colors.size(); ++i) {
    const auto& c = config.colors[i];
    const std::string where = "color " + (c.color.empty() ? "#" + std::to_string(i) : "'" + c.color + "'");
    if (c.color.empty()) return where + " has no name";
    auto outside = [](int v, int hi) { return v < 0 || v > hi; };
    if (outside(c.hue_min, 179) || outside(c.hue_max, 179)) return where + ": hue outside 0..179";
    if (outside(c.saturation_min, 255) || outside(c.saturation_max, 255) || c.saturation_min > c.saturation_max)
      return where + ": saturation not a range within 0..255";
    if (outside(c.value_min, 255) || outside(c.value_max, 255) || c.value_min > c.value_max)
      return where + ": value not a range within 0..255";
  }
  if (config.min_area_px < 1.0 || config.max_area_px < config.min_area_px) return "min_area_px/max_area_px not a range";
  if (config.min_box_fill > config.max_box_fill) return "min_box_fill/max_box_fill not a range";
  if (config.max_aspect < 1.0) return "max_aspect is below 1";
  if (config.opening_px < 0) return "opening_px is negative";
  return "";
}

namespace {

cv::Mat colorMask(const cv::Mat& hsv, const HsvColorRange& c) {
  cv::Mat mask;
  if (c.hue_min <= c.hue_max) {
    cv::inRange(hsv, cv::Scalar(c.hue_min, c.saturation_min, c.value_min),
                cv::Scalar(c.hue_max, c.saturation_max, c.value_max), mask);
    return mask;
  }
  cv::Mat high;
  cv::inRange(hsv, cv::Scalar(c.hue_min, c.saturation_min, c.value_min), cv::Scalar(179, c.saturation_max, c.value_max),
              high);
  cv::inRange(hsv, cv::Scalar(0, c.saturation_min, c.value_min), cv::Scalar(c.hue_max, c.saturation_max, c.value_max),
              mask);
  return mask | high;
}

}  // namespace

std::vector<ColorBall> detectColorBalls(const cv::Mat& image, bool bgr, const HsvBallDetectorConfig& config) {
  std::vector<ColorBall> balls;
  if (image.empty()) return balls;
  if (image.type() != CV_8UC3) throw std::invalid_argument("the color detector needs an 8-bit 3-channel image");
  cv::Mat hsv;
  cv::cvtColor(image, hsv, bgr ? cv::COLOR_BGR2HSV : cv::COLOR_RGB2HSV);
  const cv::Mat kernel =
      config.opening_px > 0
          ? cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * config.opening_px + 1, 2 * config.opening_px + 1))
          : cv::Mat();
  for (const auto& color : config.colors) {
    cv::Mat mask = colorMask(hsv, color);
    if (!kernel.empty()) cv::morphologyEx(mask, mask, cv::MORPH_OPEN, kernel);
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    for (const auto& contour : contours) {
      // Pixel count, not the polygon's area, which a 1-pixel-wide blob has none of.
      const cv::Rect box = cv::boundingRect(contour);
      cv::Mat blob = cv::Mat::zeros(box.size(), CV_8UC1);
      cv::drawContours(blob, std::vector<std::vector<cv::Point>>{contour}, 0, cv::Scalar(255), cv::FILLED, cv::LINE_8,
                       cv::noArray(), 0, -box.tl());
      const double area = cv::countNonZero(blob);
      if (area < config.min_area_px || area > config.max_area_px) continue;
      cv::Point2f center;
      float radius = 0.0f;
      cv::minEnclosingCircle(contour, center, radius);
      // The contour runs through pixel centers: the blob reaches half a pixel further.
      const double circle_fill = area / (M_PI * (radius + 0.5) * (radius + 0.5));
      const double box_fill = area / box.area();
      const double aspect = double(std::max(box.width, box.height)) / std::min(box.width, box.height);
      if (circle_fill < config.min_circle_fill || box_fill < config.min_box_fill || box_fill > config.max_box_fill ||
          aspect > config.max_aspect)
        continue;
      ColorBall ball;
      ball.color = color.color;
      ball.class_name = config.class_prefix + "/" + color.color;
      ball.box = box;
      ball.mask = blob;
      ball.area_px = area;
      ball.confidence = std::min(1.0, circle_fill);
      balls.push_back(std::move(ball));
    }
  }
  return balls;
}

}  // namespace scene_objects_plugins
