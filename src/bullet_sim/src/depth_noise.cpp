#include "bullet_sim/depth_noise.h"

#include <cmath>
#include <limits>

namespace bullet_sim {
namespace {
// Per-pixel Gaussian noise at full resolution is ~1M draws per frame: Box-Muller through
// mt19937 costs more than rendering. A xorshift64* stream seeded from the frame's SeededRandom
// stays reproducible; the sum of four 16-bit uniforms (Irwin-Hall), rescaled to unit variance,
// is close enough to a normal for sensor noise.
class FastNormal {
 public:
  explicit FastNormal(uint64_t seed) : state_(seed | 1) {}
  float operator()() {
    state_ ^= state_ >> 12;
    state_ ^= state_ << 25;
    state_ ^= state_ >> 27;
    const uint64_t r = state_ * 0x2545F4914F6CDD1DULL;
    const uint32_t sum = (r & 0xFFFF) + ((r >> 16) & 0xFFFF) + ((r >> 32) & 0xFFFF) + (r >> 48);
    // Mean 4 * 32767.5, variance 4 * 65536^2 / 12.
    return (static_cast<float>(sum) - 131070.0f) * (1.7320508f / 65536.0f);
  }

 private:
  uint64_t state_;
};
}  // namespace

void StereoDepthNoise::apply(std::vector<float>& depth, int width, int height, SeededRandom& random) const {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<float> clean = depth;
  FastNormal normal((static_cast<uint64_t>(random.uniform() * 4294967296.0) << 32) ^
                    static_cast<uint64_t>(random.uniform() * 4294967296.0));
  const float sigma_per_z2 = static_cast<float>(sigmaAt(1.0));
  const float min_range = static_cast<float>(config_.min_range), max_range = static_cast<float>(config_.max_range);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      const int i = v * width + u;
      const float z = clean[i];
      if (!(z >= min_range && z <= max_range)) {
        depth[i] = nan;
        continue;
      }
      // A jump to a neighbor larger than a few noise sigmas (and 3 cm) is an occlusion edge.
      const float jump = std::max(0.03f, 0.04f * z);
      // Neighbors outside the image count as continuous; a NaN or inf neighbor fails the test.
      auto far = [&](int j) { return !(std::abs(clean[j] - z) <= jump); };
      const bool edge = (u > 0 && far(i - 1)) || (u + 1 < width && far(i + 1)) || (v > 0 && far(i - width)) ||
                        (v + 1 < height && far(i + width));
      depth[i] = edge ? nan : z + sigma_per_z2 * z * z * normal();
    }
}
}  // namespace bullet_sim
