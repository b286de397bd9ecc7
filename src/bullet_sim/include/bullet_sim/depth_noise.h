// ZED-like stereo depth artifacts on a rendered depth image: error growing with the square of
// range (sigma_z = z^2 * sigma_d / (f * b)), no depth outside the working range, and missing
// pixels along depth discontinuities, where stereo matching fails on a real camera.
#pragma once

#include "bullet_sim/camera_model.h"
#include "bullet_sim/seeded_random.h"

#include <vector>

namespace bullet_sim {
class StereoDepthNoise {
 public:
  explicit StereoDepthNoise(const CameraConfig& config) : config_(config) {}

  double sigmaAt(double z) const {
    return z * z * config_.disparity_sigma_px / (config_.fullResolutionFocal() * config_.baseline);
  }

  // Replaces invalid pixels by NaN and perturbs the rest; `random` makes it reproducible.
  void apply(std::vector<float>& depth, int width, int height, SeededRandom& random) const;

 private:
  CameraConfig config_;
};
}  // namespace bullet_sim
