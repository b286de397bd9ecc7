// Reproducible random numbers: the same seed gives the same world and noise on every platform,
// which std::uniform_real_distribution does not promise (its algorithm is unspecified).
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

namespace bullet_sim {
class SeededRandom {
 public:
  explicit SeededRandom(uint32_t seed) : engine_(seed) {}

  // Uniform in [0, 1).
  double uniform() { return engine_() / 4294967296.0; }
  // Uniform in [center - half_range, center + half_range].
  double around(double center, double half_range) { return center + half_range * (2.0 * uniform() - 1.0); }
  // Standard normal (Box-Muller).
  double normal() {
    double u1 = uniform();
    double u2 = uniform();
    if (u1 < 1e-300) u1 = 1e-300;
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }
  bool chance(double probability) { return uniform() < probability; }

 private:
  std::mt19937 engine_;  // mt19937's output sequence is fixed by the standard
};
}  // namespace bullet_sim
