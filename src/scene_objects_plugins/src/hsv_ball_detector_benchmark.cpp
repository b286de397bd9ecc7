// Cost of the OpenCV color-ball detector per camera frame: a table-grey image with 6 yellow and
// blue shaded balls and two bins (the table_balls scene's colors), at each resolution given.
// Prints "BENCH hsv_ball_detector_ms resolution=WxH value=<median ms>" and the 95th percentile.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "scene_objects_plugins/hsv_ball_detector.h"

namespace {
cv::Mat tableImage(int width, int height) {
  const double s = width / 320.0;  // scale of a 320x180 layout
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(128, 128, 128));
  cv::rectangle(image, cv::Rect(int(20 * s), int(30 * s), int(60 * s), int(40 * s)), cv::Scalar(242, 217, 25),
                cv::FILLED);  // yellow bin
  cv::rectangle(image, cv::Rect(int(240 * s), int(30 * s), int(60 * s), int(40 * s)), cv::Scalar(25, 76, 230),
                cv::FILLED);  // blue bin
  for (int i = 0; i < 6; ++i) {
    const cv::Scalar color = i % 2 ? cv::Scalar(25, 76, 230) : cv::Scalar(242, 217, 25);
    const cv::Point center(int((110 + 25 * (i % 3)) * s), int((100 + 30 * (i / 3)) * s));
    for (int k = int(9 * s); k > 0; --k) cv::circle(image, center, k, color * (0.5 + 0.5 * (9 * s - k) / (9 * s)), -1);
  }
  return image;
}
}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::stoi(argv[1]) : 200;
  const auto config = scene_objects_plugins::defaultHsvBallDetectorConfig();
  for (const auto& size : std::vector<cv::Size>{{320, 180}, {1280, 720}}) {
    const cv::Mat image = tableImage(size.width, size.height);
    std::vector<double> ms;
    std::size_t found = 0;
    for (int i = 0; i < runs; ++i) {
      const auto start = std::chrono::steady_clock::now();
      found = scene_objects_plugins::detectColorBalls(image, false, config).size();
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    std::sort(ms.begin(), ms.end());
    std::printf("BENCH hsv_ball_detector_ms resolution=%dx%d balls=%zu value=%.3f\n", size.width, size.height, found,
                ms[ms.size() / 2]);
    std::printf("BENCH hsv_ball_detector_p95_ms resolution=%dx%d value=%.3f\n", size.width, size.height,
                ms[ms.size() * 95 / 100]);
  }
  return 0;
}
