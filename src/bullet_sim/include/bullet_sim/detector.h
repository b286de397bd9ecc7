// A YOLO stand-in: instance segmentation derived from what the camera actually rendered, so an
// occluded object is not detected and a half-visible one gets a partial mask. Seeded noise makes
// it behave like a learned detector: confidence jitter, missed detections, false positives.
#pragma once

#include "bullet_sim/rasterizer.h"
#include "bullet_sim/seeded_random.h"
#include "bullet_sim/shapes.h"

#include <string>
#include <vector>

namespace bullet_sim {
struct DetectorConfig {
  int min_pixels = 12;  // at 320x180 (a lever at 1.5 m covers ~25); scaled with image area
  double confidence_mean = 0.85;
  double confidence_jitter = 0.06;    // standard deviation
  double miss_probability = 0.03;     // per object per frame
  double false_positive_rate = 0.02;  // expected false detections per frame
};

struct Detection2D {
  std::string class_name;
  double confidence = 0.0;
  int x = 0, y = 0, width = 0, height = 0;  // box in pixels
  std::vector<uint8_t> mask;                // width x height, 255 inside
};

std::vector<Detection2D> detect(const RenderedImage& image, const std::vector<InstanceInfo>& instances,
                                const DetectorConfig& config, SeededRandom& random);
}  // namespace bullet_sim
