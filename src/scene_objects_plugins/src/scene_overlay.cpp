#include "scene_objects_plugins/scene_overlay.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <utility>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace scene_objects_plugins {

namespace {
constexpr double kMinDepth = 0.05;  // m: nearer points are not drawn (the projection blows up)

// Small plain text on a black strip whose bottom-left corner is at `corner` (kept inside the
// image): at the camera's 320x180 the labels are ~7 px high. A label that would cover one already
// drawn is left out (`drawn` holds their strips), so the most important ones, drawn first, stay
// readable where small objects crowd.
void drawLabel(cv::Mat& image, const std::string& text, cv::Point corner, const cv::Scalar& color,
               std::vector<cv::Rect>& drawn) {
  const double scale = std::max(0.6, image.cols / 640.0);
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_PLAIN, scale, 1, &baseline);
  const int height = size.height + baseline + 1;
  corner.x = std::clamp(corner.x, 0, std::max(0, image.cols - size.width));
  corner.y = std::clamp(corner.y, height - 1, std::max(height - 1, image.rows - 1));
  const cv::Rect strip(corner.x, corner.y - height + 1, size.width, height);
  for (const auto& other : drawn)
    if ((strip & other).area() > 0) return;
  drawn.push_back(strip);
  cv::rectangle(image, strip, cv::Scalar::all(0), cv::FILLED);
  cv::putText(image, text, cv::Point(corner.x, corner.y - baseline), cv::FONT_HERSHEY_PLAIN, scale, color, 1,
              cv::LINE_8);
}

void tintMask(const OverlayDetection& detection, const cv::Scalar& color, double tint, cv::Mat& image) {
  const cv::Rect box = detection.box & cv::Rect(0, 0, image.cols, image.rows);
  if (box.empty()) return;
  const bool has_mask = !detection.mask.empty() && detection.mask.type() == CV_8UC1 &&
                        detection.mask.cols == detection.box.width && detection.mask.rows == detection.box.height;
  if (!has_mask) return;
  const double keep = 1.0 - tint;
  for (int y = box.y; y < box.y + box.height; ++y) {
    const std::uint8_t* mask = detection.mask.ptr<std::uint8_t>(y - detection.box.y) + (box.x - detection.box.x);
    cv::Vec3b* pixel = image.ptr<cv::Vec3b>(y) + box.x;
    for (int x = 0; x < box.width; ++x) {
      if (!mask[x]) continue;
      for (int c = 0; c < 3; ++c) pixel[x][c] = cv::saturate_cast<std::uint8_t>(keep * pixel[x][c] + tint * color[c]);
    }
  }
}
}  // namespace

cv::Scalar classColor(const std::string& class_name) {
  // FNV-1a: stable across runs and machines, unlike std::hash.
  std::uint32_t hash = 2166136261u;
  for (unsigned char c : class_name) hash = (hash ^ c) * 16777619u;
  // A saturated, bright hue from the hash, so masks stand out from the scene's grays.
  const double hue = (hash % 360) / 60.0;
  const double f = hue - static_cast<int>(hue);
  const double channel[6][3] = {{1, f, 0}, {1 - f, 1, 0}, {0, 1, f}, {0, 1 - f, 1}, {f, 0, 1}, {1, 0, 1 - f}};
  const auto& rgb = channel[static_cast<int>(hue) % 6];
  return cv::Scalar(255 * rgb[2], 255 * rgb[1], 255 * rgb[0]);
}

bool projectToPixel(const PinholeIntrinsics& camera, const Eigen::Vector3d& point, cv::Point2d& pixel) {
  if (camera.fx <= 0.0 || camera.fy <= 0.0 || point.z() < kMinDepth) return false;
  pixel = {camera.cx + camera.fx * point.x() / point.z(), camera.cy + camera.fy * point.y() / point.z()};
  return true;
}

void drawSceneOverlay(const OverlayContent& content, cv::Mat& image) {
  if (image.empty() || image.type() != CV_8UC3) return;
  // Shapes first, labels last in order of importance: object names, track ids, detection classes.
  for (const auto& detection : content.detections) {
    const cv::Scalar color = classColor(detection.class_name);
    tintMask(detection, color, content.tint, image);
    cv::rectangle(image, detection.box, color, 1);
  }
  const int radius = std::max(2, image.cols / 160);  // small: the mask under it stays visible
  std::vector<std::pair<cv::Point2d, const OverlayTrack*>> tracks;
  for (const auto& track : content.tracks) {
    cv::Point2d pixel;
    if (!projectToPixel(content.camera, track.position_in_camera, pixel)) continue;
    const cv::Scalar color = track.stable ? cv::Scalar(0, 220, 0) : cv::Scalar(0, 160, 255);
    cv::circle(image, pixel, radius, color, track.stable ? cv::FILLED : 2, cv::LINE_AA);
    tracks.emplace_back(pixel, &track);
  }
  std::vector<std::pair<cv::Point2d, const OverlayFrame*>> frames;
  const cv::Scalar axis_colors[3] = {cv::Scalar(0, 0, 255), cv::Scalar(0, 255, 0), cv::Scalar(255, 0, 0)};
  for (const auto& frame : content.frames) {
    cv::Point2d origin;
    if (!projectToPixel(content.camera, frame.pose_in_camera.translation(), origin)) continue;
    for (int axis = 0; axis < 3; ++axis) {
      cv::Point2d tip;
      const Eigen::Vector3d end = frame.pose_in_camera * (content.axis_length * Eigen::Vector3d::Unit(axis));
      if (projectToPixel(content.camera, end, tip)) cv::line(image, origin, tip, axis_colors[axis], 2, cv::LINE_AA);
    }
    frames.emplace_back(origin, &frame);
  }
  std::vector<cv::Rect> labels;
  for (const auto& [origin, frame] : frames) {
    const std::string label = frame->name + (frame->frozen ? " (frozen)" : "") + (frame->ready ? "" : " (stale)");
    drawLabel(image, label, cv::Point(static_cast<int>(origin.x) + 4, static_cast<int>(origin.y) + 12),
              frame->ready ? cv::Scalar::all(255) : cv::Scalar(0, 0, 255), labels);
  }
  for (const auto& [pixel, track] : tracks)
    drawLabel(image, track->label, cv::Point(static_cast<int>(pixel.x) + radius + 2, static_cast<int>(pixel.y)),
              track->stable ? cv::Scalar(0, 220, 0) : cv::Scalar(0, 160, 255), labels);
  for (const auto& detection : content.detections) {
    char confidence[16];
    std::snprintf(confidence, sizeof(confidence), " %.2f", detection.confidence);
    drawLabel(image, detection.class_name + confidence, detection.box.tl() - cv::Point(0, 1),
              classColor(detection.class_name), labels);  // above its box
  }
}

}  // namespace scene_objects_plugins
