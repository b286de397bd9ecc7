// The OpenCV color-ball detector on synthetic images painted in the simulator's colors: round blobs
// of each color become detections with box-sized masks; squares, speckle and grey do not; red
// wraps through hue 0; bad configurations and images are refused with a reason.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "scene_objects_plugins/hsv_ball_detector.h"

using namespace scene_objects_plugins;

namespace {
// bullet_sim's named colors as RGB bytes, scaled by a shade as its rasterizer lights them.
cv::Scalar rgb(double r, double g, double b, double shade = 1.0) {
  return cv::Scalar(255 * r * shade, 255 * g * shade, 255 * b * shade);
}
const cv::Scalar kYellow = rgb(0.95, 0.85, 0.1);
const cv::Scalar kBlue = rgb(0.1, 0.3, 0.9);
const cv::Scalar kRed = rgb(0.85, 0.1, 0.1);

// A grey table-like background, 320x180, in RGB order.
cv::Mat background() { return cv::Mat(180, 320, CV_8UC3, rgb(0.5, 0.5, 0.5)); }

// A ball as the rasterizer shades it: darker toward one side (value only changes).
void shadedBall(cv::Mat& image, cv::Point center, int radius, double r, double g, double b) {
  for (int k = radius; k > 0; --k) {
    const double shade = 0.5 + 0.5 * double(radius - k) / radius;
    cv::circle(image, center + cv::Point(-(radius - k) / 3, -(radius - k) / 3), k, rgb(r, g, b, shade), cv::FILLED);
  }
}

std::vector<ColorBall> detect(const cv::Mat& image) {
  return detectColorBalls(image, false, defaultHsvBallDetectorConfig());
}
}  // namespace

TEST(HsvBallDetector, FindsEachColoredBallWithItsBoxAndMask) {
  cv::Mat image = background();
  shadedBall(image, {80, 90}, 12, 0.95, 0.85, 0.1);
  shadedBall(image, {200, 60}, 8, 0.1, 0.3, 0.9);
  const auto balls = detect(image);
  ASSERT_EQ(balls.size(), 2u);
  std::map<std::string, ColorBall> by_color;
  for (const auto& ball : balls) by_color[ball.color] = ball;
  ASSERT_TRUE(by_color.count("yellow"));
  ASSERT_TRUE(by_color.count("blue"));
  const auto& yellow = by_color["yellow"];
  EXPECT_EQ(yellow.class_name, "sports_ball/yellow");
  EXPECT_NEAR(yellow.box.x + yellow.box.width / 2.0, 80.5, 1.0);
  EXPECT_NEAR(yellow.box.y + yellow.box.height / 2.0, 90.5, 1.0);
  EXPECT_EQ(yellow.mask.size(), yellow.box.size());
  EXPECT_EQ(yellow.mask.type(), CV_8UC1);
  EXPECT_NEAR(yellow.area_px, M_PI * 12 * 12, 0.1 * M_PI * 12 * 12);
  EXPECT_EQ(cv::countNonZero(yellow.mask), static_cast<int>(yellow.area_px));
  EXPECT_GT(yellow.confidence, 0.8);
  EXPECT_EQ(by_color["blue"].class_name, "sports_ball/blue");
}

TEST(HsvBallDetector, BgrOrderIsHonored) {
  cv::Mat image = background();
  shadedBall(image, {100, 100}, 10, 0.1, 0.3, 0.9);  // blue in RGB
  cv::Mat bgr;
  cv::cvtColor(image, bgr, cv::COLOR_RGB2BGR);
  const auto balls = detectColorBalls(bgr, true, defaultHsvBallDetectorConfig());
  ASSERT_EQ(balls.size(), 1u);
  EXPECT_EQ(balls[0].color, "blue");
}

TEST(HsvBallDetector, RedWrapsThroughHueZero) {
  cv::Mat image = background();
  cv::circle(image, {160, 90}, 10, kRed, cv::FILLED);
  cv::circle(image, {160, 90}, 5, rgb(0.85, 0.1, 0.2), cv::FILLED);  // hue just below 180
  const auto balls = detect(image);
  ASSERT_EQ(balls.size(), 1u);
  EXPECT_EQ(balls[0].color, "red");
  EXPECT_NEAR(balls[0].area_px, M_PI * 100, 40);
}

TEST(HsvBallDetector, SquaresSpeckleAndGreyAreNotBalls) {
  cv::Mat image = background();
  cv::rectangle(image, {20, 20}, {80, 80}, kYellow, cv::FILLED);     // a bin from above
  cv::rectangle(image, {100, 20}, {200, 40}, kBlue, cv::FILLED);     // a long blue box
  cv::circle(image, {250, 150}, 1, kYellow, cv::FILLED);             // speckle
  cv::circle(image, {250, 60}, 12, rgb(0.6, 0.6, 0.6), cv::FILLED);  // a grey ball: no color
  const std::vector<cv::Point> diamond{{260, 100}, {275, 115}, {260, 130}, {245, 115}};
  cv::fillConvexPoly(image, diamond, kBlue);                                // a turned square
  cv::ellipse(image, {160, 150}, {14, 7}, 0, 0, 360, kYellow, cv::FILLED);  // a ball half hidden
  EXPECT_TRUE(detect(image).empty());
}

TEST(HsvBallDetector, TouchingBallsOfOneColorAreNotTakenForOne) {
  // Two overlapping balls are one blob that is not round: refused rather than placed between them.
  cv::Mat image = background();
  cv::circle(image, {100, 90}, 10, kYellow, cv::FILLED);
  cv::circle(image, {118, 90}, 10, kYellow, cv::FILLED);
  EXPECT_TRUE(detect(image).empty());
  // Apart, both are found.
  image = background();
  cv::circle(image, {100, 90}, 10, kYellow, cv::FILLED);
  cv::circle(image, {140, 90}, 10, kYellow, cv::FILLED);
  EXPECT_EQ(detect(image).size(), 2u);
}

TEST(HsvBallDetector, ClassPrefixAndAreaLimitsApply) {
  cv::Mat image = background();
  cv::circle(image, {100, 90}, 10, kYellow, cv::FILLED);
  cv::circle(image, {200, 90}, 30, kYellow, cv::FILLED);
  auto config = defaultHsvBallDetectorConfig();
  config.class_prefix = "ball";
  config.max_area_px = 1000;  // the 30 px one covers ~2800
  const auto balls = detectColorBalls(image, false, config);
  ASSERT_EQ(balls.size(), 1u);
  EXPECT_EQ(balls[0].class_name, "ball/yellow");
  EXPECT_NEAR(balls[0].box.x + balls[0].box.width / 2.0, 100.5, 1.0);
}

TEST(HsvBallDetector, EmptyImageHasNoBallsAndWrongTypeIsRefused) {
  EXPECT_TRUE(detect(cv::Mat()).empty());
  EXPECT_THROW(detect(cv::Mat(10, 10, CV_8UC1, cv::Scalar(0))), std::invalid_argument);
  EXPECT_THROW(detect(cv::Mat(10, 10, CV_32FC3, cv::Scalar(0, 0, 0))), std::invalid_argument);
}

TEST(HsvBallDetector, BadConfigurationsNameTheProblem) {
  EXPECT_EQ(validateConfig(defaultHsvBallDetectorConfig()), "");
  HsvBallDetectorConfig none;
  EXPECT_EQ(validateConfig(none), "no colors configured");
  auto config = defaultHsvBallDetectorConfig();
  config.colors[1].hue_max = 200;
  EXPECT_EQ(validateConfig(config), "color 'orange': hue outside 0..179");
  config = defaultHsvBallDetectorConfig();
  config.colors[0].value_min = 250;
  config.colors[0].value_max = 10;
  EXPECT_EQ(validateConfig(config), "color 'yellow': value not a range within 0..255");
  config = defaultHsvBallDetectorConfig();
  config.colors[2].color = "";
  EXPECT_EQ(validateConfig(config), "color #2 has no name");
  config = defaultHsvBallDetectorConfig();
  config.max_area_px = 1;
  EXPECT_EQ(validateConfig(config), "min_area_px/max_area_px not a range");
  config = defaultHsvBallDetectorConfig();
  config.max_aspect = 0.5;
  EXPECT_EQ(validateConfig(config), "max_aspect is below 1");
}
