#include "scene_objects_plugins/scene_overlay.h"

#include <algorithm>
#include <cmath>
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
// A segment whose ends are both in front of the camera; false (nothing drawn) otherwise.
bool projectSegment(const PinholeIntrinsics& camera, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                    cv::Point2d& pa, cv::Point2d& pb) {
  return projectToPixel(camera, a, pa) && projectToPixel(camera, b, pb);
}

void drawPolyline(const PinholeIntrinsics& camera, const std::vector<Eigen::Vector3d>& points, bool closed,
                  const cv::Scalar& color, cv::Mat& image) {
  for (std::size_t i = 0; i + 1 < points.size() + (closed ? 1 : 0); ++i) {
    cv::Point2d a, b;
    if (projectSegment(camera, points[i], points[(i + 1) % points.size()], a, b))
      cv::line(image, a, b, color, 1, cv::LINE_AA);
  }
}

// A circle of the given radius about the pose's z, at height z, in the camera frame.
std::vector<Eigen::Vector3d> ring(const Eigen::Isometry3d& pose, double radius, double z) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 24; ++i) {
    const double angle = 2.0 * M_PI * i / 24;
    points.push_back(pose * Eigen::Vector3d(radius * std::cos(angle), radius * std::sin(angle), z));
  }
  return points;
}

// Outlines only, so the image under the goal stays visible.
void drawGoalPart(const PinholeIntrinsics& camera, const OverlayGoalPart& part, cv::Mat& image) {
  const Eigen::Isometry3d& pose = part.pose_in_camera;
  const Eigen::Vector3d half = 0.5 * part.scale;
  switch (part.kind) {
    case OverlayGoalPart::Kind::Arrow: {
      // rviz: from points[0] to points[1], else along the pose's x for scale.x.
      const Eigen::Vector3d from = part.points.size() >= 2 ? pose * part.points[0] : pose.translation();
      const Eigen::Vector3d to =
          part.points.size() >= 2 ? pose * part.points[1] : pose * Eigen::Vector3d(part.scale.x(), 0, 0);
      cv::Point2d a, b;
      if (projectSegment(camera, from, to, a, b)) cv::arrowedLine(image, a, b, part.color, 2, cv::LINE_AA, 0, 0.2);
      break;
    }
    case OverlayGoalPart::Kind::Box: {
      std::vector<Eigen::Vector3d> corners;
      for (int i = 0; i < 8; ++i)
        corners.push_back(pose * Eigen::Vector3d((i & 1 ? 1 : -1) * half.x(), (i & 2 ? 1 : -1) * half.y(),
                                                 (i & 4 ? 1 : -1) * half.z()));
      for (int i = 0; i < 8; ++i)
        for (int bit : {1, 2, 4}) {
          if (i & bit) continue;  // each edge once: from the corner with the bit clear
          cv::Point2d a, b;
          if (projectSegment(camera, corners[i], corners[i | bit], a, b))
            cv::line(image, a, b, part.color, 1, cv::LINE_AA);
        }
      break;
    }
    case OverlayGoalPart::Kind::Sphere: {
      cv::Point2d center;
      if (!projectToPixel(camera, pose.translation(), center)) break;
      const int radius = std::max(1, static_cast<int>(std::lround(camera.fx * half.x() / pose.translation().z())));
      cv::circle(image, center, radius, part.color, 1, cv::LINE_AA);
      break;
    }
    case OverlayGoalPart::Kind::Cylinder: {
      const auto bottom = ring(pose, half.x(), -half.z()), top = ring(pose, half.x(), half.z());
      drawPolyline(camera, bottom, true, part.color, image);
      drawPolyline(camera, top, true, part.color, image);
      for (std::size_t i = 0; i < bottom.size(); i += bottom.size() / 4)
        drawPolyline(camera, {bottom[i], top[i]}, false, part.color, image);
      break;
    }
    case OverlayGoalPart::Kind::LineStrip: {
      std::vector<Eigen::Vector3d> points;
      for (const auto& p : part.points) points.push_back(pose * p);
      drawPolyline(camera, points, false, part.color, image);
      break;
    }
    case OverlayGoalPart::Kind::Text: break;  // with the labels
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
  for (const auto& part : content.goal) drawGoalPart(content.camera, part, image);
  std::vector<cv::Rect> labels;
  // The selected goal's label first: what the operator is looking for.
  for (const auto& part : content.goal) {
    cv::Point2d at;
    if (part.kind != OverlayGoalPart::Kind::Text ||
        !projectToPixel(content.camera, part.pose_in_camera.translation(), at))
      continue;
    drawLabel(image, part.text, cv::Point(static_cast<int>(at.x), static_cast<int>(at.y)), part.color, labels);
  }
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
