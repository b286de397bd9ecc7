// Cost of the first-person overlay per camera frame, as the scene_overlay node spends it: the
// image converted from rgb8 to bgr8, then a door scene drawn on it (panel and lever masks, six
// ball masks, eight persistent detections, four scene object frames), at each resolution given.
// Prints "BENCH scene_overlay_ms resolution=WxH value=<median ms>" and the 95th percentile.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "scene_objects_plugins/scene_overlay.h"

namespace {
using scene_objects_plugins::OverlayContent;

OverlayContent doorScene(int width, int height) {
  const double s = width / 320.0;
  OverlayContent content;
  content.camera = {277.0 * s, 277.0 * s, width / 2.0, height / 2.0};
  auto mask = [&](const std::string& name, cv::Rect box, bool round) {
    scene_objects_plugins::OverlayDetection d;
    d.class_name = name;
    d.confidence = 0.9;
    d.box = cv::Rect(int(box.x * s), int(box.y * s), int(box.width * s), int(box.height * s));
    d.mask = cv::Mat::zeros(d.box.height, d.box.width, CV_8UC1);
    if (round)
      cv::circle(d.mask, {d.box.width / 2, d.box.height / 2}, std::min(d.box.width, d.box.height) / 2, 255, -1);
    else
      d.mask.setTo(255);
    content.detections.push_back(d);
  };
  mask("door_panel", {90, 10, 140, 170}, false);
  mask("door_lever", {190, 95, 16, 7}, false);
  for (int i = 0; i < 6; ++i) mask(i % 2 ? "sports_ball/blue" : "sports_ball/yellow", {20 + 12 * i, 140, 10, 10}, true);
  for (int i = 0; i < 8; ++i) {
    scene_objects_plugins::OverlayTrack track;
    track.label = "#" + std::to_string(i);
    track.position_in_camera = {-0.5 + 0.12 * i, 0.3, 1.5};
    track.stable = i % 3 != 0;
    content.tracks.push_back(track);
  }
  for (int i = 0; i < 4; ++i) {
    scene_objects_plugins::OverlayFrame frame;
    frame.name = "object_" + std::to_string(i);
    frame.pose_in_camera.translation() = Eigen::Vector3d(-0.3 + 0.2 * i, 0.0, 1.3);
    frame.frozen = i == 0;
    content.frames.push_back(frame);
  }
  return content;
}
}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::stoi(argv[1]) : 200;
  for (const auto& size : std::vector<cv::Size>{{320, 180}, {1280, 720}}) {
    const cv::Mat rgb(size, CV_8UC3, cv::Scalar(120, 110, 100));
    const OverlayContent content = doorScene(size.width, size.height);
    std::vector<double> ms;
    cv::Mat bgr;
    for (int i = 0; i < runs; ++i) {
      const auto start = std::chrono::steady_clock::now();
      cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
      scene_objects_plugins::drawSceneOverlay(content, bgr);
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    std::sort(ms.begin(), ms.end());
    std::printf("BENCH scene_overlay_ms resolution=%dx%d value=%.3f\n", size.width, size.height, ms[ms.size() / 2]);
    std::printf("BENCH scene_overlay_p95_ms resolution=%dx%d value=%.3f\n", size.width, size.height,
                ms[ms.size() * 95 / 100]);
  }
  return 0;
}
